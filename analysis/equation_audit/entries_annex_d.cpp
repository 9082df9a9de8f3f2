#include "audit_entry.hpp"
namespace puma::equation_audit {
std::vector<AuditEntry> annex_d_entries() { return {}; }
}
