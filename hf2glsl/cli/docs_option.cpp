#include "hf2glsl/cli/docs_option.hpp"

#include <iostream>

#include "hf2glsl/cli/bash_completion.hpp"
#include "hf2glsl/cli/help_texts.hpp"
#include "hf2glsl/cli/man_page.hpp"
#include "hf2glsl/cli/version.hpp"

namespace hf::cli {
namespace {

void generate(const CLI::App& app, const std::string& program, const std::string& kind) {
    const std::string man_prefix = "man:";
    if (kind == "man") {
        std::cout << man_page(app, program, project_version());
    } else if (kind.rfind(man_prefix, 0) == 0) {
        const std::string sub_name = kind.substr(man_prefix.size());
        const CLI::App* sub = nullptr;
        try {
            sub = app.get_subcommand(sub_name);
        } catch (const CLI::OptionNotFound&) {
            throw CLI::ValidationError("--generate-docs", "no subcommand '" + sub_name + "'");
        }
        std::cout << man_page(*sub, program + " " + sub_name, project_version());
    } else if (kind == "bash-completion") {
        std::cout << bash_completion(app, program);
    } else if (kind == "check-help") {
        const std::vector<std::string> missing = missing_help_texts(app, program);
        for (const std::string& line : missing) {
            std::cerr << line << "\n";
        }
        if (!missing.empty()) {
            throw CLI::RuntimeError(1);
        }
    } else {
        throw CLI::ValidationError("--generate-docs", "expected man, man:<subcommand>, "
                                                      "bash-completion or check-help, not '" +
                                                          kind + "'");
    }
    throw CLI::Success();
}

} // namespace

void add_docs_option(CLI::App& app, const std::string& program) {
    app.add_option_function<std::string>(
           "--generate-docs",
           [&app, program](const std::string& kind) { generate(app, program, kind); },
           "Print the man page (man, man:<subcommand>), the bash completion (bash-completion) "
           "or the options without a help text (check-help) instead of running; the build "
           "uses it")
        ->group("");
}

} // namespace hf::cli
