#include "audit_entry.hpp"
namespace puma::equation_audit {
std::vector<AuditEntry> chapter3_entries() { return {}; }
}
