// The version of the project and the git commit the library was built from (for
// `puma --version` and the provenance of reports).
#pragma once

namespace puma {

const char* build_version() noexcept;
const char* build_commit() noexcept;

}  // namespace puma

// The same as string expressions, for code that formats them directly.
#define PUMA_VERSION (::puma::build_version())
#define PUMA_GIT_COMMIT (::puma::build_commit())
