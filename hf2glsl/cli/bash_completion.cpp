#include "hf2glsl/cli/bash_completion.hpp"

#include <sstream>

#include "hf2glsl/cli/cli_tree.hpp"

namespace hf::cli {
namespace {

/// The option names of `app` as typed, separated by spaces: all of them, or those that read a
/// value.
std::string option_words(const CLI::App& app, bool only_with_value) {
    std::string words;
    for (const CLI::Option* option : shown_options(app)) {
        if (!option->nonpositional() || (only_with_value && !takes_value(*option))) {
            continue;
        }
        for (const std::string& name : option->get_snames()) {
            words += (words.empty() ? "-" : " -") + name;
        }
        for (const std::string& name : option->get_lnames()) {
            words += (words.empty() ? "--" : " --") + name;
        }
    }
    return words;
}

void write_case(std::ostringstream& out, const std::string& label, const CLI::App& app) {
    out << "        " << label << ")\n"
        << "            options=\"" << option_words(app, false) << "\"\n"
        << "            values=\"" << option_words(app, true) << "\"\n"
        << "            ;;\n";
}

} // namespace

std::string bash_completion(const CLI::App& app, const std::string& program) {
    std::string subcommand_names;
    for (const CLI::App* sub : shown_subcommands(app)) {
        subcommand_names += (subcommand_names.empty() ? "" : " ") + sub->get_name();
    }
    std::ostringstream out;
    out << "# bash completion for " << program << ", generated from its command line definitions"
        << " (its --help), do not edit.\n"
        << "_" << program << "() {\n"
        << "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}\n"
        << "    local subcommands=\"" << subcommand_names << "\" command=\"\" word\n"
        << "    for word in \"${COMP_WORDS[@]:1:COMP_CWORD-1}\"; do\n"
        << "        if [[ \" $subcommands \" == *\" $word \"* ]]; then\n"
        << "            command=$word\n"
        << "            break\n"
        << "        fi\n"
        << "    done\n"
        << "    local options values\n"
        << "    case $command in\n";
    write_case(out, "\"\"", app);
    for (const CLI::App* sub : shown_subcommands(app)) {
        write_case(out, sub->get_name(), *sub);
    }
    out << "    esac\n"
        << "    if [[ -n $prev && \" $values \" == *\" $prev \"* ]]; then\n"
        << "        mapfile -t COMPREPLY < <(compgen -f -- \"$cur\")\n"
        << "    elif [[ $cur == -* ]]; then\n"
        << "        mapfile -t COMPREPLY < <(compgen -W \"$options\" -- \"$cur\")\n"
        << "    elif [[ -z $command && -n $subcommands ]]; then\n"
        << "        mapfile -t COMPREPLY < <(compgen -W \"$subcommands\" -- \"$cur\")\n"
        << "    else\n"
        << "        mapfile -t COMPREPLY < <(compgen -f -- \"$cur\")\n"
        << "    fi\n"
        << "}\n"
        << "complete -o filenames -F _" << program << " " << program << "\n";
    return out.str();
}

} // namespace hf::cli
