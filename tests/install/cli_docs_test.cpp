// The generators behind --generate-docs (hf2glsl/cli/), on small CLI11 trees.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hf2glsl/cli/bash_completion.hpp"
#include "hf2glsl/cli/help_texts.hpp"
#include "hf2glsl/cli/man_page.hpp"

namespace {

TEST(HelpTexts, NamesEveryOptionAndSubcommandWithoutOne) {
    CLI::App app{"tool: does things"};
    std::string value;
    bool flag = false;
    app.add_option("-o,--output", value, "Where to write");
    app.add_flag("--quiet", flag);
    CLI::App* sub = app.add_subcommand("draw");
    sub->add_option("model", value);
    EXPECT_EQ(hf::cli::missing_help_texts(app, "tool"),
              (std::vector<std::string>{"tool: option --quiet has no help text",
                                        "tool: subcommand draw has no help text",
                                        "tool draw: option model has no help text"}));
}

TEST(HelpTexts, EmptyWhenEverythingIsDescribed) {
    CLI::App app{"tool: does things"};
    std::string value;
    app.add_option("-o,--output", value, "Where to write");
    app.add_subcommand("draw", "Draws");
    EXPECT_TRUE(hf::cli::missing_help_texts(app, "tool").empty());
}

TEST(ManPage, WritesNameSynopsisOptionsDefaultsAndNotes) {
    CLI::App app{"tool: draws a model"};
    std::string model;
    std::string size = "8x8";
    bool quiet = false;
    app.add_option("model", model, "The .hf file")->required();
    app.add_option("--size", size, "Image size")->capture_default_str();
    app.add_flag("-q,--quiet", quiet, "Say nothing");
    app.add_flag("--secret", quiet, "Hidden")->group("");
    app.footer("Exit status: 0.");
    EXPECT_EQ(hf::cli::man_page(app, "tool", "1.2.3"),
              ".\\\" Generated from the command line definitions of tool (its --help), do not "
              "edit.\n"
              ".TH TOOL 1 \"\" \"tool 1.2.3\" \"User Commands\"\n"
              ".SH NAME\ntool \\- draws a model\n"
              ".SH SYNOPSIS\n.B tool\n[\\fIOPTIONS\\fR] \\fImodel\\fR\n"
              ".SH OPTIONS\n"
              ".TP\n\\fB\\-h\\fR, \\fB\\-\\-help\\fR\nPrint this help message and exit\n"
              ".TP\n\\fImodel\\fR\nThe .hf file\n"
              ".TP\n\\fB\\-\\-size\\fR \\fITEXT\\fR\nImage size (default: 8x8)\n"
              ".TP\n\\fB\\-q\\fR, \\fB\\-\\-quiet\\fR\nSay nothing\n"
              ".SH NOTES\nExit status: 0.\n");
}

TEST(ManPage, SubcommandPageRefersToItsProgram) {
    CLI::App app{"tool: draws"};
    CLI::App* sub = app.add_subcommand("draw", "Draws a model");
    const std::string page = hf::cli::man_page(*sub, "tool draw", "1.0");
    EXPECT_NE(page.find(".TH TOOL-DRAW 1 \"\" \"tool 1.0\""), std::string::npos) << page;
    EXPECT_NE(page.find(".SH NAME\ntool\\-draw \\- Draws a model\n"), std::string::npos) << page;
    EXPECT_NE(page.find(".SH SEE ALSO\n\\fBtool\\fR(1)\n"), std::string::npos) << page;
}

TEST(BashCompletion, ListsSubcommandsOptionsAndThoseThatTakeValues) {
    CLI::App app{"tool: draws"};
    std::string value;
    bool flag = false;
    CLI::App* sub = app.add_subcommand("draw", "Draws");
    sub->add_option("-o,--output", value, "Where");
    sub->add_flag("--quiet", flag, "Quiet");
    const std::string script = hf::cli::bash_completion(app, "tool");
    EXPECT_NE(script.find("    local subcommands=\"draw\" command=\"\" word\n"), std::string::npos)
        << script;
    EXPECT_NE(script.find("        draw)\n"
                          "            options=\"-h --help -o --output --quiet\"\n"
                          "            values=\"-o --output\"\n"),
              std::string::npos)
        << script;
    EXPECT_NE(script.find("complete -o filenames -F _tool tool\n"), std::string::npos) << script;
}

} // namespace
