#pragma once
// The version line both programs print for --version.

#include <string>

namespace hf::cli {

/// The project version, from project(... VERSION ...) in CMakeLists.txt ("0.1.0").
std::string project_version();

/// "<program> <version> (git <commit>)", with ", with local changes" when the checkout had
/// uncommitted changes, or "<program> <version> (no git commit: not built from a git checkout)".
/// The commit is the one of the last build.
std::string version_line(const std::string& program);

} // namespace hf::cli
