#include "hf2glsl/cli/cli_tree.hpp"

namespace hf::cli {

std::vector<const CLI::Option*> shown_options(const CLI::App& app) {
    return app.get_options([](const CLI::Option* option) { return !option->get_group().empty(); });
}

std::vector<const CLI::App*> shown_subcommands(const CLI::App& app) {
    return app.get_subcommands([](const CLI::App* sub) { return !sub->get_group().empty(); });
}

std::string option_names(const CLI::Option& option) {
    if (!option.nonpositional()) {
        return option.get_name(true, false);
    }
    std::string names;
    for (const std::string& name : option.get_snames()) {
        names += (names.empty() ? "-" : ", -") + name;
    }
    for (const std::string& name : option.get_lnames()) {
        names += (names.empty() ? "--" : ", --") + name;
    }
    return names;
}

bool takes_value(const CLI::Option& option) { return option.get_expected_max() > 0; }

} // namespace hf::cli
