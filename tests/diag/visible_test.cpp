// Diagnostics never print raw control characters or invalid UTF-8 from the input: in text they
// are shown by name (the caret still under the right character), in JSON escaped.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "aip/diag/diagnostic.hpp"
#include "aip/diag/render.hpp"
#include "aip/diag/source.hpp"
#include "aip/diag/visible.hpp"
#include "aip/temporal/io/network_file.hpp"

namespace aip::diag {
namespace {

TEST(Visible, ControlsAndInvalidBytesAreShownByName) {
  EXPECT_EQ(visible("a\x1b[2Jb"), "a\\x1b[2Jb");
  EXPECT_EQ(visible("t\tab\x7f"), "t\tab\\x7f");
  EXPECT_EQ(visible("csi\xc2\x9b" "0m"), "csi\\u009b0m");
  EXPECT_EQ(visible("bad\xff\xc0\xaf"), "bad\\xff\\xc0\\xaf");
  EXPECT_EQ(visible("schritt_\xc3\xa4 \xe2\x86\x92"), "schritt_\xc3\xa4 \xe2\x86\x92");
  EXPECT_EQ(first_invalid_utf8("ok \xc3\xa4 \xed\xa0\x80"), 6U);  // a surrogate
  EXPECT_FALSE(first_invalid_utf8("ok \xc3\xa4"));
}

// A network file whose unknown relation is an escape sequence that would clear the screen and
// set the window's title.
std::string rendered(bool json) {
  SourceManager sources;
  DiagnosticEngine diags;
  FileId id = sources.add("evil\x1b]0;pwned\x07.net", "a [\x1b[2J] b\n");
  (void)temporal::read_networks(sources, id, diags);
  if (json) return render_json(sources, diags.diagnostics());
  std::ostringstream out;
  render_text(out, sources, diags.diagnostics());
  return out.str();
}

TEST(Visible, TextDiagnosticsShowEscapesByName) {
  std::string text = rendered(false);
  EXPECT_EQ(text.find('\x1b'), std::string::npos) << text;
  EXPECT_EQ(text.find('\x07'), std::string::npos) << text;
  EXPECT_NE(text.find("evil\\x1b]0;pwned\\x07.net:1:4: error: unknown relation '\\x1b'"), std::string::npos) << text;
  // The caret is under the named character, as wide as its name.
  EXPECT_NE(text.find("a [\\x1b[2J] b\n   ^~~~\n"), std::string::npos) << text;
}

TEST(Visible, JsonDiagnosticsEscapeControlsAndReplaceInvalidBytes) {
  std::string json = rendered(true);
  EXPECT_EQ(json.find('\x1b'), std::string::npos) << json;
  EXPECT_NE(json.find("\\u001b"), std::string::npos) << json;
  EXPECT_EQ(json_escape("a\x7f\xc2\x9b\xff"), "a\\u007f\\u009b\\ufffd");
}

TEST(Visible, ANetworkFileThatIsNotUtf8IsRefusedAtTheByte) {
  SourceManager sources;
  DiagnosticEngine diags;
  FileId id = sources.add("latin1.net", "task1 [<] task2\nt\xe4tig [<] task1\n");
  temporal::NetworkFile f = temporal::read_networks(sources, id, diags);
  ASSERT_EQ(diags.diagnostics().size(), 1U);
  EXPECT_EQ(diags.diagnostics()[0].id, DiagId::net_not_utf8);
  EXPECT_EQ(sources.position(diags.diagnostics()[0].range).line, 2U);
  EXPECT_EQ(sources.position(diags.diagnostics()[0].range).column, 2U);
  EXPECT_TRUE(f.networks.empty());
}

}  // namespace
}  // namespace aip::diag
