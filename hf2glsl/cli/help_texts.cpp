#include "hf2glsl/cli/help_texts.hpp"

#include "hf2glsl/cli/cli_tree.hpp"

namespace hf::cli {

std::vector<std::string> missing_help_texts(const CLI::App& app, const std::string& name) {
    std::vector<std::string> missing;
    for (const CLI::Option* option : app.get_options()) {
        if (option->get_description().empty()) {
            missing.push_back(name + ": option " + option_names(*option) + " has no help text");
        }
    }
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        const std::string sub_name = name + " " + sub->get_name();
        if (sub->get_description().empty()) {
            missing.push_back(name + ": subcommand " + sub->get_name() + " has no help text");
        }
        const std::vector<std::string> inner = missing_help_texts(*sub, sub_name);
        missing.insert(missing.end(), inner.begin(), inner.end());
    }
    return missing;
}

} // namespace hf::cli
