#include "core/codes/knot_table.hpp"

#include "core/base/file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace knot::core {
namespace {

// One cell with where it starts in the file.
struct Cell {
  std::string text;
  std::size_t line = 0;
  std::size_t column = 0;  // 1-based byte column of the cell's first character
  bool quoted = false;     // text starts one byte after `column`
};

// A record (one row of cells) and the line it starts on.
struct Record {
  std::vector<Cell> cells;
  std::size_t line = 0;
};

std::string where(const std::string& source, std::size_t line, std::size_t column) {
  return source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

// Splits the text into records. Quoted cells ("...", with "" for a quote) may hold
// delimiters and newlines; in unquoted cells a delimiter inside brackets or braces
// belongs to the cell, so [4, 6, 2] needs no quotes even in CSV.
Result<std::vector<Record>> splitRecords(std::string_view text, char delim, const std::string& source) {
  std::vector<Record> records;
  std::size_t i = 0, line = 1, lineStart = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = lineStart = 3;  // UTF-8 byte-order mark
  Record rec;
  Cell cell;
  bool atCellStart = true, any = false;
  int depth = 0;
  auto finishCell = [&] {
    if (!cell.quoted) cell.text = trim(cell.text);  // leading blanks are skipped already
    rec.cells.push_back(std::move(cell));
    cell = Cell();
    atCellStart = true;
    depth = 0;
  };
  auto finishRecord = [&] {
    finishCell();
    bool blank = rec.cells.size() == 1 && rec.cells[0].text.empty() && !rec.cells[0].quoted;
    if (!blank) records.push_back(std::move(rec));
    rec = Record();
    any = false;
  };
  while (i < text.size()) {
    const char ch = text[i];
    if (atCellStart) {
      if (!any) rec.line = line;
      any = true;
      cell.line = line;
      cell.column = i - lineStart + 1;
      atCellStart = false;
      // Leading blanks before an opening quote.
      std::size_t j = i;
      while (j < text.size() && (text[j] == ' ' || (text[j] == '\t' && delim != '\t'))) ++j;
      if (j < text.size() && text[j] == '"') {
        cell.quoted = true;
        cell.column = j - lineStart + 1;
        i = j + 1;
        while (true) {
          if (i >= text.size())
            return Error::input(where(source, cell.line, cell.column) + "quoted cell not closed");
          if (text[i] == '"') {
            if (i + 1 < text.size() && text[i + 1] == '"') {
              cell.text += '"';
              i += 2;
              continue;
            }
            ++i;
            break;
          }
          if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
          }
          cell.text += text[i++];
        }
        // After the closing quote: blanks, then a delimiter or the end of the line.
        while (i < text.size() && (text[i] == ' ' || text[i] == '\r' || (text[i] == '\t' && delim != '\t'))) ++i;
        if (i < text.size() && text[i] != delim && text[i] != '\n')
          return Error::input(where(source, line, i - lineStart + 1) + "text after a quoted cell");
        continue;
      }
      cell.column = j - lineStart + 1;
      i = j;
      continue;
    }
    if (ch == '\n') {
      finishRecord();
      ++i;
      ++line;
      lineStart = i;
      continue;
    }
    if (ch == delim && depth == 0) {
      finishCell();
      ++i;
      continue;
    }
    if (ch == '\r') { ++i; continue; }
    if (delim != '\t') {
      if (ch == '[' || ch == '{' || ch == '(') ++depth;
      if ((ch == ']' || ch == '}' || ch == ')') && depth > 0) --depth;
    }
    cell.text += ch;
    ++i;
  }
  if (any || !atCellStart) finishRecord();
  return records;
}

std::string joinNames(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

const KnotTableRow* KnotTable::find(std::string_view name) const {
  for (const KnotTableRow& r : rows)
    if (r.name == name) return &r;
  return nullptr;
}

TableCodeKind codeKindOfColumn(std::string_view column) {
  std::string c(column);
  std::transform(c.begin(), c.end(), c.begin(), [](unsigned char x) { return std::tolower(x); });
  if (c.find("pd") != std::string::npos) return TableCodeKind::PD;
  if (c.find("dt") != std::string::npos) return TableCodeKind::DT;
  return TableCodeKind::Gauss;
}

Result<ParsedCode> parseTableCode(std::string_view cell, TableCodeKind kind, std::optional<PlanarDiagram>* diagram) {
  ParsedCode out;
  switch (kind) {
    case TableCodeKind::PD: {
      auto pd = parsePDCode(cell);
      if (!pd) return pd.error();
      if (diagram) *diagram = pd.value();
      return parsedCodeOfPD(pd.value());
    }
    case TableCodeKind::DT: {
      auto closed = parseDTCode(cell);
      if (!closed) return closed.error();
      out.format = CodeFormat::DT;
      out.closed = closed.value();
      out.open = closed->cut(0);
      return out;
    }
    case TableCodeKind::Gauss: {
      // KnotInfo's signed integers, or the paper's or O/U notation of an open string;
      // every row is a closed code (its open string is cut before pass 0).
      auto parsed = parseKnotCode(cell);
      if (parsed && parsed->format != CodeFormat::DT) {
        if (!parsed->closed) parsed->closed = parsed->open.closure();
        parsed->open = parsed->closed->cut(0);
        return parsed;
      }
      // All labels even: parseKnotCode took it for DT, but this column holds Gauss codes.
      auto g = parseGaussCode(cell);
      if (!g) return parsed ? g.error() : parsed.error();
      out.format = CodeFormat::Signed;
      out.closed = g->closure();
      out.open = out.closed->cut(0);
      return out;
    }
  }
  return Error::internal("parseTableCode(): unknown code kind");
}

Result<KnotTable> parseKnotTable(std::string_view text, const std::string& source, const KnotTableOptions& options) {
  char delim = options.delimiter;
  if (!delim) {
    std::string_view header = text.substr(0, text.find('\n'));
    delim = header.find('\t') != std::string_view::npos ? '\t' : ',';
  }
  auto records = splitRecords(text, delim, source);
  if (!records) return records.error();
  if (records->empty()) return Error::input(where(source, 1, 1) + "empty table: expected a header line with a 'name' column");
  KnotTable table;
  table.source = source;
  const Record& head = records->front();
  for (const Cell& c : head.cells) table.columns.push_back(c.text);
  auto columnIndex = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < table.columns.size(); ++i)
      if (table.columns[i] == name) return static_cast<int>(i);
    return -1;
  };
  const int nameCol = columnIndex("name");
  if (nameCol < 0)
    return Error::input(where(source, head.line, 1) + "no 'name' column (the header has: " +
                        joinNames(table.columns) + ")");
  int codeCol = -1;
  if (!options.column.empty()) {
    codeCol = columnIndex(options.column);
    if (codeCol < 0)
      return Error::input(where(source, head.line, 1) + "no column '" + options.column + "' (the header has: " +
                          joinNames(table.columns) + ")");
  } else {
    for (const std::string& c : options.preference)
      if ((codeCol = columnIndex(c)) >= 0) break;
    if (codeCol < 0)
      return Error::input(where(source, head.line, 1) + "no code column: expected one of " +
                          joinNames(options.preference) + " (the header has: " + joinNames(table.columns) + ")");
  }
  table.codeColumn = table.columns[codeCol];
  table.kind = codeKindOfColumn(table.codeColumn);

  std::map<std::string, std::size_t> seen;
  for (std::size_t r = 1; r < records->size(); ++r) {
    const Record& rec = (*records)[r];
    if (rec.cells.size() != table.columns.size()) {
      const Cell& at = rec.cells.size() > table.columns.size() ? rec.cells[table.columns.size()] : rec.cells.back();
      return Error::input(where(source, at.line, at.column) + "the row has " + std::to_string(rec.cells.size()) +
                          " cells, the header " + std::to_string(table.columns.size()));
    }
    KnotTableRow row;
    row.line = rec.line;
    for (std::size_t c = 0; c < rec.cells.size(); ++c) row.cells[table.columns[c]] = rec.cells[c].text;
    const Cell& nameCell = rec.cells[nameCol];
    row.name = nameCell.text;
    if (row.name.empty()) return Error::input(where(source, nameCell.line, nameCell.column) + "empty name");
    if (auto it = seen.find(row.name); it != seen.end())
      return Error::input(where(source, nameCell.line, nameCell.column) + "name '" + row.name +
                          "' already used on line " + std::to_string(it->second));
    seen.emplace(row.name, row.line);
    const Cell& codeCell = rec.cells[codeCol];
    auto code = parseTableCode(codeCell.text, table.kind, &row.diagram);
    if (!code) {
      const Error& e = code.error();
      // Point into the cell; the column counts bytes of the file's line.
      std::size_t col = codeCell.column + (codeCell.quoted ? 1 : 0) + e.offset.value_or(0);
      Error out = e;
      out.offset.reset();
      out.length = 0;
      out.message = where(source, codeCell.line, col) + "column '" + table.codeColumn + "' of '" + row.name +
                    "': " + e.message;
      return out;
    }
    row.code = code.value();
    table.rows.push_back(std::move(row));
  }
  return table;
}

Result<KnotTable> loadKnotTable(const std::string& path, const KnotTableOptions& options) {
  auto text = readBoundedFile(path, kMaxTableBytes);
  if (!text) return text.error().prefixed("the knot table: ");
  return parseKnotTable(*text, path, options);
}

}  // namespace knot::core
