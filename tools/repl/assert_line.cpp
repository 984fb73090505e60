// An assertion typed at the prompt: read by the network-file reader (so a malformed relation gets
// the same diagnostic as in a file), then added to the network or refused with its conflict.
#include <algorithm>
#include <cctype>

#include "aip/temporal/io/network_file.hpp"
#include "session.hpp"

namespace aip::repl {

namespace {

// The reader takes a line starting with an integer for GQR. Node names may be integers here
// (networks loaded from GQR files are named 0 … n-1), so the first byte of an integer first or
// last word is replaced by one that no name starts with (a UTF-8 continuation byte, different for
// the two words so that `0 < 1` stays two nodes). Names are taken back from the original text,
// and the byte offsets, hence the diagnostics, do not move.
struct Shielded {
  std::string text;
  std::vector<std::pair<std::string, std::string>> renamed;  // shielded word, original word
};

Shielded shield_integer_names(const std::string& line, std::span<const Word> words) {
  auto all_digits = [](const std::string& w) {
    auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
    return !w.empty() && std::all_of(w.begin(), w.end(), digit);
  };
  Shielded out{line, {}};
  char mark = '\x80';
  for (const Word* w : {&words.front(), &words.back()}) {
    if (all_digits(w->text) && out.text[w->range.begin] == w->text.front()) {
      out.text[w->range.begin] = mark;
      out.renamed.emplace_back(out.text.substr(w->range.begin, w->text.size()), w->text);
    }
    if (words.front().text != words.back().text) ++mark;  // the same name stays one node
  }
  return out;
}

// A reader message may quote a node name: quote the original instead.
void unshield(std::string& message, const Shielded& s) {
  for (const auto& [shielded, original] : s.renamed) {
    for (std::size_t at = message.find(shielded); at != std::string::npos; at = message.find(shielded, at)) {
      message.replace(at, shielded.size(), original);
      at += original.size();
    }
  }
}

void move_to(diag::SourceRange& r, diag::FileId file) {
  if (r.valid()) r.file = file;
}

}  // namespace

void Session::assert_line(diag::FileId file, const std::string& line) {
  std::vector<Word> words = split_words(line, file);
  diag::SourceManager scratch;
  Shielded shielded = shield_integer_names(line, words);
  diag::FileId scratch_id = scratch.add(sources_.session_name(), shielded.text);
  diag::DiagnosticEngine diags;
  // The line was checked for UTF-8 (Session::execute); the shielding bytes are not UTF-8.
  temporal::NetworkFile parsed = temporal::read_networks(scratch, scratch_id, diags, {.require_utf8 = false});

  // The ranges point into the scratch copy; the session line has the same bytes.
  std::vector<diag::Diagnostic> found = diags.diagnostics();
  std::optional<diag::SourceRange> empty_set;
  std::erase_if(found, [&](diag::Diagnostic& d) {
    move_to(d.range, file);
    unshield(d.message, shielded);
    for (diag::Note& n : d.notes) {
      move_to(n.range, file);
      unshield(n.message, shielded);
    }
    if (d.id != diag::DiagId::net_empty_set) return false;
    empty_set = d.range;  // reported below as the reason for refusing
    return true;
  });
  reporter_.report(found);
  if (diags.has_errors() || parsed.networks.empty()) return;

  const temporal::ParsedNetwork& p = parsed.networks.front();
  auto name_of = [&](temporal::NodeId id) {
    diag::SourceRange at = p.network.node(id).where;
    return line.substr(at.begin, at.end - at.begin);
  };
  auto session_node = [&](temporal::NodeId id) {
    diag::SourceRange at = p.network.node(id).where;
    move_to(at, file);
    return network_.node(name_of(id), at);
  };
  if (p.assertions.empty()) {  // `a = a`: nothing to assert, but the node exists now
    for (temporal::NodeId i = 0; i < p.network.size(); ++i) session_node(i);
    return;
  }
  temporal::Assertion a = p.assertions.front();
  std::string text = name_of(a.from) + ' ' + to_string(a.relation) + ' ' + name_of(a.to);
  diag::SourceRange whole{file, words.front().range.begin, words.back().range.end};  // without a comment
  if (a.relation.is_empty()) {
    reporter_.report(diag::DiagId::repl_empty_set, empty_set.value_or(whole), text);
    return;
  }
  temporal::NodeId from = session_node(a.from);
  temporal::NodeId to = session_node(a.to);
  temporal::AssertionNetwork::AddResult r = network_.add(from, to, a.relation, whole);
  if (!r.accepted) {
    reporter_.report(refusal(network_, r.conflict, whole, text, RefusedFrom::prompt));
    return;
  }
  if (r.undecided) {
    reporter_.report(diag::DiagId::repl_undecided, whole, text);
  }
}

}  // namespace aip::repl
