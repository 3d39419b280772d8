#include "hf2glsl/cli/version.hpp"

namespace hf::cli {

// Written at build time by cmake/git_commit.cmake (hfsketch_git_commit.cpp).
extern const char* const k_git_commit;
extern const bool k_git_local_changes;

std::string project_version() { return HFSKETCH_VERSION; }

std::string version_line(const std::string& program) {
    const std::string commit = k_git_commit;
    const std::string head = program + " " + project_version();
    if (commit.empty()) {
        return head + " (no git commit: not built from a git checkout)";
    }
    return head + " (git " + commit + (k_git_local_changes ? ", with local changes)" : ")");
}

} // namespace hf::cli
