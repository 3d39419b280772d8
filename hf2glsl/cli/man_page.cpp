#include "hf2glsl/cli/man_page.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "hf2glsl/cli/cli_tree.hpp"

namespace hf::cli {
namespace {

/// `text` as roff body text: backslashes and minus signs escaped, and a line that would start
/// with a control character ('.' or '\'') guarded by \&.
std::string roff(const std::string& text) {
    std::string out;
    bool line_start = true;
    for (const char c : text) {
        if (line_start && (c == '.' || c == '\'')) {
            out += "\\&";
        }
        if (c == '\\') {
            out += "\\e";
        } else if (c == '-') {
            out += "\\-";
        } else {
            out += c;
        }
        line_start = c == '\n';
    }
    return out;
}

std::string page_name(const std::string& name) {
    std::string page = name;
    std::replace(page.begin(), page.end(), ' ', '-');
    return page;
}

/// The description without the "<program>: " it starts with in --help.
std::string summary(const CLI::App& app, const std::string& name) {
    std::string text = app.get_description();
    const std::string prefix = name + ": ";
    if (text.rfind(prefix, 0) == 0) {
        text = text.substr(prefix.size());
    }
    return text;
}

std::string option_heading(const CLI::Option& option) {
    std::string heading;
    if (!option.nonpositional()) {
        return "\\fI" + roff(option_names(option)) + "\\fR";
    }
    for (const std::string& name : option.get_snames()) {
        heading += (heading.empty() ? "" : ", ") + std::string("\\fB\\-") + roff(name) + "\\fR";
    }
    for (const std::string& name : option.get_lnames()) {
        heading += (heading.empty() ? "" : ", ") + std::string("\\fB\\-\\-") + roff(name) + "\\fR";
    }
    if (takes_value(option)) {
        const std::string type = option.get_type_name();
        heading += " \\fI" + roff(type.empty() ? "VALUE" : type) + "\\fR";
    }
    return heading;
}

} // namespace

std::string man_page(const CLI::App& app, const std::string& name, const std::string& version) {
    const std::string page = page_name(name);
    std::string upper = page;
    std::transform(upper.begin(), upper.end(), upper.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    const std::string program = name.substr(0, name.find(' '));
    const std::vector<const CLI::Option*> options = shown_options(app);
    const std::vector<const CLI::App*> subcommands = shown_subcommands(app);

    std::ostringstream out;
    out << ".\\\" Generated from the command line definitions of " << program
        << " (its --help), do not edit.\n";
    out << ".TH " << upper << " 1 \"\" \"" << program << " " << version
        << "\" \"User Commands\"\n";
    out << ".SH NAME\n" << roff(page) << " \\- " << roff(summary(app, program)) << "\n";
    out << ".SH SYNOPSIS\n.B " << roff(name) << "\n";
    if (!subcommands.empty()) {
        out << "\\fICOMMAND\\fR ";
    }
    out << "[\\fIOPTIONS\\fR]";
    for (const CLI::Option* option : options) {
        if (!option->nonpositional()) {
            out << " \\fI" << roff(option_names(*option)) << "\\fR";
        }
    }
    out << "\n";
    if (!subcommands.empty()) {
        out << ".SH COMMANDS\n";
        for (const CLI::App* sub : subcommands) {
            out << ".TP\n\\fB" << roff(sub->get_name()) << "\\fR\n"
                << roff(summary(*sub, program)) << "; see \\fB"
                << roff(page_name(name + " " + sub->get_name())) << "\\fR(1).\n";
        }
    }
    if (!options.empty()) {
        out << ".SH OPTIONS\n";
        for (const CLI::Option* option : options) {
            out << ".TP\n" << option_heading(*option) << "\n" << roff(option->get_description());
            if (!option->get_default_str().empty()) {
                out << " (default: " << roff(option->get_default_str()) << ")";
            }
            out << "\n";
        }
    }
    if (!app.get_footer().empty()) {
        out << ".SH NOTES\n" << roff(app.get_footer()) << "\n";
    }
    std::vector<std::string> see_also;
    if (name != program) {
        see_also.push_back(program);
    }
    for (const CLI::App* sub : subcommands) {
        see_also.push_back(page_name(name + " " + sub->get_name()));
    }
    if (!see_also.empty()) {
        out << ".SH SEE ALSO\n";
        for (std::size_t i = 0; i < see_also.size(); ++i) {
            out << "\\fB" << roff(see_also[i]) << "\\fR(1)" << (i + 1 < see_also.size() ? ",\n" : "\n");
        }
    }
    return out.str();
}

} // namespace hf::cli
