// The man page, the completions and docs/cli.md's table come from the subcommands' help
// (app/cli/help_docs.cpp): each names every command and every option it takes.
#include "app/cli/help_docs.hpp"

#include <gtest/gtest.h>

#include "app/cli/cli.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// roff escapes every hyphen: "--size" is "\-\-size" in the man page.
std::string roffed(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '-' ? std::string("\\-") : std::string(1, c);
  return out;
}

TEST(HelpDocs, EveryCommandAndOptionIsInEachDocument) {
  const std::string man = manPage(), bash = bashCompletion(), zsh = zshCompletion(), table = commandTable();
  EXPECT_EQ(man.rfind(".TH KNOTBENCH 1 ", 0), 0u);
  EXPECT_EQ(zsh.rfind("#compdef knotbench\n", 0), 0u);
  EXPECT_TRUE(has(bash, "complete -o filenames -F _knotbench knotbench\n"));
  for (const Subcommand& s : subcommands()) {
    EXPECT_TRUE(has(man, "\n.SS " + s.name + "\n")) << s.name;
    EXPECT_TRUE(has(table, "\n| `" + s.name + "` | ")) << s.name;
    const std::size_t b = bash.find("\n    " + s.name + ") opts=\"");
    ASSERT_NE(b, std::string::npos) << s.name;
    const std::string opts = bash.substr(b, bash.find('\n', b + 1) - b);
    const std::size_t z = zsh.find("\n    " + s.name + ")\n");
    ASSERT_NE(z, std::string::npos) << s.name;
    const std::string zopts = zsh.substr(z, zsh.find(";;", z) - z);
    for (const std::string& o : s.optionNames()) {
      EXPECT_TRUE(has(opts, " " + o + " ") || has(opts, "\"" + o + " ") || has(opts, " " + o + "\""))
          << s.name << " " << o;
      EXPECT_TRUE(has(zopts, "'*" + o + "[") || has(zopts, "'*" + o + "=[")) << s.name << " " << o;
    }
    for (const OptionHelp& o : s.options) {
      EXPECT_TRUE(has(man, ".B " + roffed(o.names))) << s.name << " " << o.names;
      EXPECT_TRUE(has(table, "`" + o.names)) << s.name << " " << o.names;
    }
  }
}

TEST(HelpDocs, TheManPageAndDocsCliNameEveryEnvironmentVariable) {
  const std::string man = manPage();
  const std::string doc = test::readFile(std::string(KNOT_SOURCE_DIR) + "/docs/cli.md");
  const std::size_t env = doc.find("\n## Environment\n");
  ASSERT_NE(env, std::string::npos);
  const std::string section = doc.substr(env, doc.find("\n## ", env + 1) - env);
  ASSERT_FALSE(environmentVariables().empty());
  for (const EnvironmentVariable& v : environmentVariables()) {
    EXPECT_TRUE(has(man, ".TP\n.B " + v.name + "\n")) << v.name;
    EXPECT_TRUE(has(section, "\n| `" + v.name + "` | ")) << v.name;
  }
  EXPECT_LT(man.find(".SH EXIT STATUS"), man.find(".SH ENVIRONMENT"));
}

TEST(HelpDocs, TextIsEscapedForEachFormat) {
  // A table cell holds no line break and no bare pipe; roff no unescaped leading dot.
  const std::string table = commandTable();
  for (std::size_t at = table.find('\n'); at != std::string::npos && at + 1 < table.size(); at = table.find('\n', at + 1))
    EXPECT_EQ(table[at + 1], '|') << table.substr(at, 80);
  const std::string man = manPage();
  EXPECT_FALSE(has(man, "\n'")) << "a line starting with a quote is a roff request";
  // zsh: no unescaped ':' or brackets inside an option's text.
  const std::string zsh = zshCompletion();
  EXPECT_TRUE(has(zsh, "'*--size=[image size (default 1280x720; each side at most 8192)]:WxH:_files'"))
      << zsh.substr(zsh.find("--size"), 120);
  EXPECT_TRUE(has(zsh, "'*--key=[keys\\: a camera key (repeat)]:T\\:AZ\\:EL\\[\\:DIST\\]:_files'"))
      << zsh.substr(zsh.find("--key"), 120);
}

}  // namespace
}  // namespace knot::app
