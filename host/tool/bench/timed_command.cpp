#include "host/tool/bench/timed_command.hpp"

#include <cstdlib>
#include <fcntl.h>
#include <iterator>
#include <spawn.h>
#include <sys/wait.h>

#include "host/render/stopwatch.hpp"
#include "host/tool/bench/bench_rows.hpp"

extern char** environ;

namespace hf::tool::bench {

namespace {

/// Environment variables that switch the drivers' on-disk shader caches off (Mesa, NVIDIA).
constexpr const char* k_no_shader_cache[] = {"MESA_SHADER_CACHE_DISABLE=true",
                                             "__GL_SHADER_DISK_CACHE=0"};

/// This process's environment, with the shader caches switched off when `cold`, else with
/// those variables removed.
std::vector<std::string> command_environment(bool cold) {
    std::vector<std::string> env;
    for (char** entry = environ; *entry != nullptr; ++entry) {
        const std::string text = *entry;
        bool cache_variable = false;
        for (const char* variable : k_no_shader_cache) {
            const std::string name =
                std::string(variable).substr(0, std::string(variable).find('=') + 1);
            cache_variable = cache_variable || text.rfind(name, 0) == 0;
        }
        if (!cache_variable) {
            env.push_back(text);
        }
    }
    if (cold) {
        env.insert(env.end(), std::begin(k_no_shader_cache), std::end(k_no_shader_cache));
    }
    return env;
}

} // namespace

void switch_shader_caches_off() {
    for (const char* variable : k_no_shader_cache) {
        putenv(const_cast<char*>(variable));
    }
}

double time_command(const std::vector<std::string>& argv, bool cold) {
    std::vector<std::string> env_text = command_environment(cold);
    std::vector<char*> env;
    for (std::string& entry : env_text) {
        env.push_back(entry.data());
    }
    env.push_back(nullptr);
    std::vector<char*> args;
    for (const std::string& arg : argv) {
        args.push_back(const_cast<char*>(arg.c_str()));
    }
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const render::Clock::time_point start = render::Clock::now();
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
        throw BenchFailure{"cannot run " + argv[0]};
    }
    int status = 0;
    waitpid(pid, &status, 0);
    const double ms = render::milliseconds_since(start);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::string command;
        for (const std::string& arg : argv) {
            command += (command.empty() ? "" : " ") + arg;
        }
        throw BenchFailure{"'" + command + "' failed"};
    }
    return ms;
}

} // namespace hf::tool::bench
