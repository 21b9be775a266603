#include "app/lang/source.hpp"

#include "app/exec/values.hpp"
#include "core/base/file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace knot::app {

std::string_view SourceFile::line(int n) const {
  if (n < 1) return {};
  std::size_t begin = 0;
  for (int i = 1; i < n; ++i) {
    begin = text.find('\n', begin);
    if (begin == std::string::npos) return {};
    ++begin;
  }
  std::size_t end = text.find('\n', begin);
  if (end == std::string::npos) end = text.size();
  std::string_view v(text.data() + begin, end - begin);
  if (!v.empty() && v.back() == '\r') v.remove_suffix(1);
  return v;
}

core::Result<SourcePtr> loadSourceFile(const std::string& path) {
  auto text = core::readBoundedFile(path, kMaxScriptBytes);
  if (!text) return text.error();
  std::string dir = std::filesystem::path(path).parent_path().string();
  return makeSource(path, std::move(text).value(), dir.empty() ? "." : dir);
}

SourcePtr makeSource(std::string name, std::string text, std::string dir) {
  auto f = std::make_shared<SourceFile>();
  f->name = std::move(name);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte-order mark
  f->text = std::move(text);
  f->dir = std::move(dir);
  return f;
}

std::string SourceLoc::str() const {
  if (!file) return "<unknown>";
  return file->name + ":" + std::to_string(line) + ":" + std::to_string(col);
}

int Diagnostic::exitCode() const {
  switch (kind) {
    case DiagnosticKind::Script: return 2;
    case DiagnosticKind::Runtime: return 3;
    case DiagnosticKind::Mismatch: return 1;
  }
  return 3;
}

namespace {

bool isContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// Appends the source line of `loc` and a caret line under its text.
void appendSnippet(std::string& out, const SourceLoc& loc) {
  if (!loc.valid()) return;
  std::string_view text = loc.file->line(loc.line);
  // The byte where the column starts.
  int col = 1;
  std::size_t at = 0;
  while (at < text.size() && col < loc.col) {
    ++at;
    while (at < text.size() && isContinuationByte(text[at])) ++at;
    ++col;
  }
  // A long line is shown around the column only: 40 bytes before it, 60 from it.
  std::size_t from = at > 40 ? at - 40 : 0;
  while (from > 0 && isContinuationByte(text[from])) --from;
  std::size_t to = std::min(text.size(), at + 60);
  while (to < text.size() && isContinuationByte(text[to])) ++to;
  const bool cutHead = from > 0, cutTail = to < text.size();
  const std::string_view shownLine = text.substr(from, to - from);
  out += "  ";
  if (cutHead) out += "…";
  out += core::printable(shownLine);
  if (cutTail) out += "…";
  out += "\n  ";
  if (cutHead) out += ' ';
  // Walk to the column, keeping tabs so that the caret lines up.
  std::size_t i = from;
  while (i < at) {
    out += text[i] == '\t' ? '\t' : ' ';
    ++i;
    while (i < at && isContinuationByte(text[i])) ++i;
  }
  out += '^';
  // Underline the rest of the construct, within what is shown of this line.
  std::size_t end = std::min(to, i + std::max<std::size_t>(loc.length, 1));
  if (i < to) ++i;
  while (i < to && isContinuationByte(text[i])) ++i;
  for (; i < end; ++i)
    if (!isContinuationByte(text[i])) out += '~';
  out += '\n';
}

}  // namespace

std::string formatDiagnostic(const Diagnostic& d) {
  std::string out;
  if (d.loc.valid()) out += d.loc.str() + ": ";
  out += "error: " + core::printable(d.message) + "\n";
  appendSnippet(out, d.loc);
  for (const auto& [loc, note] : d.notes) {
    if (loc.valid()) out += loc.str() + ": ";
    out += "note: " + core::printable(note) + "\n";
  }
  return out;
}

}  // namespace knot::app
