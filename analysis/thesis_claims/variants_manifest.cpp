#include "variants_manifest.hpp"

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "puma560/io/strict_json.hpp"
#include "puma560/output/printable.hpp"

namespace puma::claims {

namespace {

// Ordered: the verdicts of expect.claims keep the manifest's order.
using json = nlohmann::ordered_json;

std::string type_name(const json& v) { return v.type_name(); }

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ManifestError(origin_ + ": key '" + key + "': " + what);
  }

  // `obj` is an object with exactly the keys `required` (and possibly some of `optional`).
  void keys(const json& obj, const std::string& key, const std::vector<std::string>& required,
            const std::vector<std::string>& optional = {}) const {
    if (!obj.is_object()) fail(key, "expected an object, got " + type_name(obj));
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const bool known = std::find(required.begin(), required.end(), it.key()) != required.end() ||
                         std::find(optional.begin(), optional.end(), it.key()) != optional.end();
      if (!known) {
        std::string list;
        for (const std::vector<std::string>* l : {&required, &optional})
          for (const std::string& k : *l) list += (list.empty() ? "" : ", ") + k;
        fail(join(key, it.key()), "unknown key (expected one of: " + list + ")");
      }
    }
    for (const std::string& k : required)
      if (!obj.contains(k)) fail(join(key, k), "missing");
  }

  std::string text(const json& v, const std::string& key) const {
    if (!v.is_string()) fail(key, "expected a string, got " + type_name(v));
    const std::string s = v.get<std::string>();
    if (s.empty()) fail(key, "expected a non-empty string");
    for (const char c : s)  // a line break echoed in a message forges a line; a NUL cuts it
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        fail(key, "expected a string without control characters, got '" + puma::printable(s) + "'");
    return s;
  }

  std::string one_of(const json& v, const std::string& key,
                     const std::vector<std::string>& allowed) const {
    const std::string s = text(v, key);
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "'" : ", '") + a + "'";
      fail(key, "expected one of " + list + ", got '" + s + "'");
    }
    return s;
  }

  static std::string join(const std::string& parent, const std::string& k) {
    return parent.empty() ? k : parent + "." + k;
  }

 private:
  std::string origin_;
};

const std::vector<std::string> kStatuses = {"completed", "diverged", "failed"};

// The verdicts an expectation may name (not_measured is never a finding).
const std::vector<Verdict> kExpectableVerdicts = {Verdict::holds, Verdict::does_not_hold,
                                                  Verdict::not_evaluable};

VariantExpectation read_expectation(const Reader& r, const json& v, const std::string& key,
                                    const std::vector<std::string>& claim_ids) {
  r.keys(v, key, {}, {"status", "claims"});
  if (v.empty()) r.fail(key, "expected at least one of: status, claims");
  VariantExpectation e;
  if (v.contains("status")) {
    const json& s = v.at("status");
    const std::string k = key + ".status";
    if (s.is_array()) {
      if (s.empty()) r.fail(k, "expected a status or a non-empty list of statuses");
      for (std::size_t i = 0; i < s.size(); ++i)
        e.status.push_back(r.one_of(s[i], k + "[" + std::to_string(i) + "]", kStatuses));
    } else {
      e.status.push_back(r.one_of(s, k, kStatuses));
    }
  }
  if (v.contains("claims")) {
    const json& c = v.at("claims");
    const std::string k = key + ".claims";
    if (!c.is_object() || c.empty())
      r.fail(k, "expected a non-empty object: claim id -> verdict, got " + type_name(c));
    std::vector<std::string> verdicts;
    for (const Verdict x : kExpectableVerdicts) verdicts.emplace_back(to_string(x));
    for (auto it = c.begin(); it != c.end(); ++it) {
      const std::string ck = k + "." + it.key();
      if (std::find(claim_ids.begin(), claim_ids.end(), it.key()) == claim_ids.end()) {
        std::string list;
        for (const std::string& id : claim_ids) list += (list.empty() ? "" : ", ") + id;
        r.fail(ck, "no such claim (the claims are " + list + ")");
      }
      const std::string s = r.one_of(it.value(), ck, verdicts);
      for (const Verdict x : kExpectableVerdicts)
        if (s == to_string(x)) e.claims.emplace_back(it.key(), x);
    }
  }
  return e;
}

}  // namespace

std::vector<std::string> claim_ids() {
  std::vector<std::string> ids;
  for (const Claim& c : evaluate_claims({})) ids.push_back(c.id);
  return ids;
}

std::vector<VariantEntry> parse_variants_manifest(const std::string& text,
                                                  const std::string& origin,
                                                  const std::vector<std::string>& claim_ids) {
  const Reader r(origin);
  // Duplicate keys, NUL bytes and deep nesting are errors (the shared strict parser).
  const json doc = puma::io::parse_strict_json<ManifestError, json>(text, origin);
  if (!doc.is_object()) r.fail("(top level)", "expected an object, got " + type_name(doc));
  r.keys(doc, "", {"format", "variants"});
  if (r.text(doc.at("format"), "format") != kVariantsFormat)
    r.fail("format", "expected '" + std::string(kVariantsFormat) + "', got '" +
                         puma::printable(doc.at("format").get<std::string>()) + "'");
  const json& list = doc.at("variants");
  if (!list.is_array()) r.fail("variants", "expected a list, got " + type_name(list));
  std::vector<VariantEntry> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = "variants[" + std::to_string(i) + "]";
    const json& v = list[i];
    r.keys(v, key, {"file", "variant_of", "choice", "finding", "expect"});
    VariantEntry e;
    e.file = r.text(v.at("file"), key + ".file");
    if (e.file.find('/') != std::string::npos || e.file.size() < 6 ||
        e.file.substr(e.file.size() - 5) != ".json" || e.file == kVariantsManifestFile)
      r.fail(key + ".file",
             "expected the name of a scenario file (*.json) of the variants folder, got '" +
                 e.file + "'");
    e.variant_of = r.text(v.at("variant_of"), key + ".variant_of");
    e.choice = r.text(v.at("choice"), key + ".choice");
    e.finding = r.text(v.at("finding"), key + ".finding");
    e.expect = read_expectation(r, v.at("expect"), key + ".expect", claim_ids);
    out.push_back(std::move(e));
  }
  return out;
}

void check_variants_folder(const std::vector<VariantEntry>& entries, const std::string& origin,
                           const std::vector<std::string>& files,
                           const std::vector<std::string>& reference_names) {
  const Reader r(origin);
  std::set<std::string> listed;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string key = "variants[" + std::to_string(i) + "]";
    const VariantEntry& e = entries[i];
    if (!listed.insert(e.file).second) r.fail(key + ".file", "'" + e.file + "' is listed twice");
    if (std::find(files.begin(), files.end(), e.file) == files.end())
      r.fail(key + ".file", "'" + e.file + "' is not a file of the variants folder");
    if (std::find(reference_names.begin(), reference_names.end(), e.variant_of) ==
        reference_names.end()) {
      std::string list;
      for (const std::string& n : reference_names) list += (list.empty() ? "" : ", ") + n;
      r.fail(key + ".variant_of",
             "'" + e.variant_of + "' names no reference scenario (they are: " + list + ")");
    }
  }
  for (const std::string& f : files)
    if (!listed.count(f))
      throw ManifestError(origin + ": the variants folder has '" + f +
                          "', which the manifest does not list (add an entry for it)");
}

}  // namespace puma::claims
