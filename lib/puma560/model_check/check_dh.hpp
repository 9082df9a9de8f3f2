// The guard behind `puma check-dh`: a model data file against the published reference
// (reference_values.hpp), in four groups, each listing every difference it finds so a
// failure reads as a diff:
//   data_file         the file parses and passes the loader's validation (parse_model)
//   values            every numeric entry (DH table, limits, inertial, motor, friction,
//                     gravity, tool) equals the reference
//   named_poses       forward kinematics of the file's table at qz, qr, qstretch (DH product
//                     and closed form, l6 = 0 and 0.1 m) equals the values derived by hand
//                     from the reference table (tests/golden/test_hand_values.cpp)
//   singular_factors  the stored closed form det J = a2 (d4 c3 - a3 s3)(d4 s23 + a2 c2 +
//                     a3 c23) s5 equals the determinant of the file's Jacobian; the file's
//                     Jacobian is singular on the loci the reference table predicts (elbow
//                     angle, shoulder cylinder, s5 = 0); the loci's numbers match
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "puma560/model_check/reference_values.hpp"

namespace puma {

// One compared quantity that differs (or could not be compared: `note` says why).
struct DhCheckDifference {
  std::string key;       // "joints[2].dh.a_prev_m (elbow)", "qz l6=0 p_0E.x", ...
  double reference = 0;  // the expected value
  double actual = 0;     // the value from the file (NaN when there is none)
  std::string note;      // "missing from the file", "not a number", ... (empty otherwise)
};

struct DhCheckGroup {
  std::string name;
  std::string description;
  bool ran = false;  // false when a previous failure made the group impossible to run
  bool pass = false;
  int compared = 0;            // quantities compared
  double worst_deviation = 0;  // max |actual - reference| over the compared quantities
  double tolerance = 0;
  std::string summary;  // one line
  std::vector<DhCheckDifference> differences;
};

struct DhCheckReport {
  std::string file;       // origin of the checked data
  std::string reference;  // origin of the reference
  std::vector<DhCheckGroup> groups;
  bool pass() const;
};

// Every numeric leaf of a model data file's JSON text, keyed as in reference_values.hpp.
// Throws ModelError (naming `origin`) when the text is not JSON or has no one meaning: a key
// given twice in an object, a NUL byte, nesting deeper than 64 levels
// (lib/puma560/io/strict_json.hpp).
DataEntries data_entries(std::string_view json_text, std::string_view origin);

// Runs the four groups on `file_json` (named `file_origin` in the report) against
// `reference`. Throws ModelError only when data_entries does (the text is not JSON, or a key
// is given twice); every other problem is a failed group.
DhCheckReport check_dh(std::string_view file_json, std::string_view file_origin,
                       const DataEntries& reference, std::string_view reference_origin);

}  // namespace puma
