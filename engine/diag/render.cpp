// Text and JSON rendering of diagnostics.
#include "aip/diag/render.hpp"

#include <fmt/format.h>

namespace aip::diag {

namespace {

const char* colour_of(Severity s) {
  switch (s) {
    case Severity::note: return "\x1b[1;36m";
    case Severity::warning: return "\x1b[1;35m";
    case Severity::error: return "\x1b[1;31m";
  }
  return "";
}

// The caret line: spaces (tabs kept, so it aligns) up to the range, '^' then '~' to its end.
std::string caret_line(std::string_view line, std::uint32_t from, std::uint32_t to) {
  std::string out;
  std::uint32_t col = 0;
  for (std::size_t i = 0; i < line.size() && col < from; ++i) {
    auto c = static_cast<unsigned char>(line[i]);
    if ((c & 0xC0U) == 0x80U) continue;
    out += c == '\t' ? '\t' : ' ';
    ++col;
  }
  while (col < from) {
    out += ' ';
    ++col;
  }
  out += '^';
  for (std::uint32_t c = from + 1; c < to; ++c) out += '~';
  return out;
}

void render_one(std::ostream& out, const SourceManager& sources, Severity severity, SourceRange range,
                std::string_view message, const TextStyle& style) {
  const char* bold = style.color ? "\x1b[1m" : "";
  const char* reset = style.color ? "\x1b[0m" : "";
  const char* sev = style.color ? colour_of(severity) : "";
  if (!range.valid() || range.file >= sources.size()) {
    out << bold << style.program << ": " << reset << sev << to_string(severity) << ": " << reset << bold << message
        << reset << '\n';
    return;
  }
  const SourceFile& f = sources.file(range.file);
  LineCol b = f.position(range.begin);
  LineCol e = f.position(range.end > range.begin ? range.end : range.begin + 1);
  std::optional<std::string> name = style.position_name ? style.position_name(range.file, b) : std::nullopt;
  out << bold;
  if (!name) out << f.path() << ':' << b.line << ':' << b.column << ": ";
  else if (!name->empty()) out << *name << ": ";
  out << reset << sev << to_string(severity) << ": " << reset << bold << message << reset << '\n';
  std::string_view line = f.line_text(b.line);
  std::uint32_t to = e.line == b.line ? e.column - 1 : utf8_columns(line) + 1;
  if (to <= b.column - 1) to = b.column;
  out << line << '\n';
  out << (style.color ? "\x1b[1;32m" : "") << caret_line(line, b.column - 1, to) << reset << '\n';
}

void json_position(std::string& out, const SourceManager& sources, SourceRange r) {
  if (!r.valid() || r.file >= sources.size()) return;
  const SourceFile& f = sources.file(r.file);
  LineCol b = f.position(r.begin);
  LineCol e = f.position(r.end);
  out += fmt::format(R"(,"file":"{}","line":{},"column":{},"end_line":{},"end_column":{})", json_escape(f.path()),
                     b.line, b.column, e.line, e.column);
}

}  // namespace

std::string json_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) out += fmt::format("\\u{:04x}", c);
        else out += ch;
    }
  }
  return out;
}

void render_text(std::ostream& out, const SourceManager& sources, const Diagnostic& d, const TextStyle& style) {
  render_one(out, sources, d.severity, d.range, d.message, style);
  for (const Note& n : d.notes) render_one(out, sources, Severity::note, n.range, n.message, style);
}

void render_text(std::ostream& out, const SourceManager& sources, std::span<const Diagnostic> ds,
                 const TextStyle& style) {
  for (const Diagnostic& d : ds) render_text(out, sources, d, style);
}

std::string render_json(const SourceManager& sources, std::span<const Diagnostic> ds) {
  std::string out = "[";
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const Diagnostic& d = ds[i];
    if (i) out += ',';
    out += fmt::format(R"({{"id":"{}","severity":"{}","message":"{}")", info(d.id).name, to_string(d.severity),
                       json_escape(d.message));
    json_position(out, sources, d.range);
    out += R"(,"notes":[)";
    for (std::size_t k = 0; k < d.notes.size(); ++k) {
      if (k) out += ',';
      out += fmt::format(R"({{"id":"{}","message":"{}")", info(d.notes[k].id).name, json_escape(d.notes[k].message));
      json_position(out, sources, d.notes[k].range);
      out += '}';
    }
    out += "]}";
  }
  out += "]\n";
  return out;
}

}  // namespace aip::diag
