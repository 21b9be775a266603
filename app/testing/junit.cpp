#include "app/testing/junit.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "core/base/markup.hpp"
#include "render/image.hpp"

namespace knot::app {

namespace fs = std::filesystem;

namespace {

// Appends code point `cp` as UTF-8.
void putUtf8(std::string& out, unsigned cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Whether XML 1.0 may hold code point `cp`.
bool allowedInXml(unsigned cp) {
  return cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
         (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
}

// The bytes of one UTF-8 sequence starting with `b` (0 for a byte no sequence starts with),
// and the bits it contributes to the code point.
std::size_t utf8Lead(unsigned char b, unsigned& bits) {
  static const struct {
    unsigned char mask, lead;
    std::size_t length;
  } kinds[] = {{0x80, 0x00, 1}, {0xE0, 0xC0, 2}, {0xF0, 0xE0, 3}, {0xF8, 0xF0, 4}};
  for (const auto& k : kinds) {
    if ((b & k.mask) != k.lead) continue;
    bits = b & static_cast<unsigned char>(~k.mask);
    return k.length;
  }
  return 0;
}

// `s` with malformed UTF-8 and the characters XML cannot hold (the escape of a progress
// bar) replaced by U+FFFD.
std::string xmlSafe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    unsigned cp = 0;
    const std::size_t len = utf8Lead(static_cast<unsigned char>(s[i]), cp);
    bool ok = len > 0 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      const unsigned char c = static_cast<unsigned char>(s[i + k]);
      ok = (c & 0xC0) == 0x80;
      cp = (cp << 6) | (c & 0x3F);
    }
    static const unsigned kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    if (!ok || cp < kMin[len] || !allowedInXml(cp)) {
      putUtf8(out, 0xFFFD);
      i += ok ? len : 1;
      continue;
    }
    out.append(s, i, len);
    i += len;
  }
  return out;
}

// `s` escaped for XML text, or with `attribute` for an attribute value (whose line breaks
// and tabs must be character references to survive).
std::string escape(const std::string& s, bool attribute) {
  std::string out;
  for (char c : core::escapeMarkup(xmlSafe(s))) {
    if (c == '\r')
      out += "&#13;";
    else if (attribute && c == '\n')
      out += "&#10;";
    else if (attribute && c == '\t')
      out += "&#9;";
    else
      out += c;
  }
  return out;
}

std::string attr(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + escape(value, true) + "\"";
}

std::string secondsText(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s < 0 ? 0.0 : s);
  return buf;
}

// "tests/scripts/overhand_views.kb" -> "tests.scripts.overhand_views", as CI systems group
// test cases by the dotted class name.
std::string classname(const std::string& script) {
  std::string out;
  fs::path path(script);
  path.replace_extension();
  for (const fs::path& part : path) {
    const std::string p = part.string();
    if (p.empty() || p == "." || p == ".." || p == "/") continue;
    out += (out.empty() ? "" : ".") + p;
  }
  return out.empty() ? "script" : out;
}

const char* kindName(CheckKind k) {
  switch (k) {
    case CheckKind::Golden:
      return "golden";
    case CheckKind::Value:
      return "value";
    case CheckKind::Script:
      return "script";
  }
  return "value";
}

// One "key: value" line of a test case's <system-out>, on one line.
void keyLine(std::string& out, const std::string& key, const std::string& value) {
  if (value.empty()) return;
  std::string v = value;
  for (char& c : v)
    if (c == '\n' || c == '\r') c = ' ';
  out += key + ": " + v + "\n";
}

std::string testcaseXml(const ScriptResult& s, const CheckResult& c) {
  std::string x = "    <testcase" + attr("name", c.name) + attr("classname", classname(s.script)) +
                  attr("file", s.script);
  if (c.line > 0) x += attr("line", std::to_string(c.line));
  x += attr("time", secondsText(c.seconds)) + ">\n";
  const std::string body = c.detail.empty() ? c.message : c.detail;
  switch (c.status) {
    case CheckStatus::Passed:
      break;
    case CheckStatus::Failed:
      x += "      <failure" + attr("type", kindName(c.kind)) + attr("message", c.message) + ">" +
           escape(body, false) + "</failure>\n";
      break;
    case CheckStatus::Error:
      x += "      <error" + attr("type", kindName(c.kind)) + attr("message", c.message) + ">" +
           escape(body, false) + "</error>\n";
      break;
    case CheckStatus::Skipped:
      x += "      <skipped" + attr("message", c.message) + "/>\n";
      break;
  }
  std::string out;
  keyLine(out, "check", kindName(c.kind));
  keyLine(out, "location", c.location);
  keyLine(out, "message", c.message);
  keyLine(out, "golden", c.golden);
  keyLine(out, "measured", c.measured);
  keyLine(out, "allowed", c.allowed);
  keyLine(out, "written", c.written);
  keyLine(out, "update", c.update);
  for (const std::string& n : c.notes) keyLine(out, "note", n);
  for (const std::string* img : {&c.actual, &c.expected, &c.diff, &c.candidate})
    if (!img->empty()) out += "[[ATTACHMENT|" + *img + "]]\n";
  x += "      <system-out>" + escape(out, false) + "</system-out>\n";
  return x + "    </testcase>\n";
}

}  // namespace

std::string junitXml(const std::vector<ScriptResult>& scripts, const ShardInfo& shard) {
  const TestTotals all = totals(scripts);
  double time = 0;
  for (const ScriptResult& s : scripts) time += s.seconds;
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites" + attr("name", "knotbench test") + attr("tests", std::to_string(all.tests())) +
       attr("failures", std::to_string(all.failed)) + attr("errors", std::to_string(all.errors)) +
       attr("time", secondsText(time)) + ">\n";
  for (const ScriptResult& s : scripts) {
    const TestTotals t = totals({s});
    x += "  <testsuite" + attr("name", s.script) + attr("tests", std::to_string(t.tests())) +
         attr("failures", std::to_string(t.failed)) + attr("errors", std::to_string(t.errors)) +
         attr("skipped", std::to_string(t.skipped)) + attr("time", secondsText(s.seconds)) + ">\n";
    x += "    <properties>\n";
    x += "      <property" + attr("name", "exit_code") + attr("value", std::to_string(s.exitCode)) + "/>\n";
    if (shard.sharded()) {
      x += "      <property" + attr("name", "shard") +
           attr("value", std::to_string(shard.index) + "/" + std::to_string(shard.count)) + "/>\n";
      x += "      <property" + attr("name", "suite_scripts") +
           attr("value", std::to_string(shard.suiteScripts)) + "/>\n";
    }
    x += "    </properties>\n";
    for (const CheckResult& c : s.checks) x += testcaseXml(s, c);
    if (!s.output.empty()) x += "    <system-out>" + escape(s.output, false) + "</system-out>\n";
    if (!s.errors.empty()) x += "    <system-err>" + escape(s.errors, false) + "</system-err>\n";
    x += "  </testsuite>\n";
  }
  return x + "</testsuites>\n";
}

core::Result<void> writeJUnit(const std::string& path, const std::vector<ScriptResult>& scripts,
                              const ShardInfo& shard) {
  if (auto ok = render::createParentFolders(path); !ok) return ok.error();
  return render::writeFileAtomic(path, junitXml(scripts, shard));
}

namespace {

struct DocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};

bool named(const xmlNode* n, const char* name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

std::string prop(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return {};
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

bool hasProp(const xmlNode* n, const char* name) {
  return xmlHasProp(n, reinterpret_cast<const xmlChar*>(name));
}

std::string text(const xmlNode* n) {
  xmlChar* v = xmlNodeGetContent(n);
  if (!v) return {};
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

double number(const std::string& s) { return s.empty() ? 0 : std::strtod(s.c_str(), nullptr); }

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A test case's <system-out> as written by testcaseXml.
void readCaseOutput(const std::string& out, CheckResult& c) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("[[ATTACHMENT|", 0) == 0 && endsWith(line, "]]")) {
      const std::string p = line.substr(13, line.size() - 15);
      if (endsWith(p, ".actual.png"))
        c.actual = p;
      else if (endsWith(p, ".expected.png"))
        c.expected = p;
      else if (endsWith(p, ".diff.png"))
        c.diff = p;
      else if (endsWith(p, ".candidate.png"))
        c.candidate = p;
      continue;
    }
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon);
    const std::string value = line.substr(colon + 2);
    if (key == "check")
      c.kind = value == "golden"   ? CheckKind::Golden
               : value == "script" ? CheckKind::Script
                                   : CheckKind::Value;
    else if (key == "location")
      c.location = value;
    else if (key == "message" && c.message.empty())
      c.message = value;
    else if (key == "golden")
      c.golden = value;
    else if (key == "measured")
      c.measured = value;
    else if (key == "allowed")
      c.allowed = value;
    else if (key == "written")
      c.written = value;
    else if (key == "update")
      c.update = value;
    else if (key == "note")
      c.notes.push_back(value);
  }
}

CheckResult readCase(const xmlNode* tc) {
  CheckResult c;
  c.kind = CheckKind::Value;
  c.name = prop(tc, "name");
  c.seconds = number(prop(tc, "time"));
  c.line = std::atoi(prop(tc, "line").c_str());
  for (const xmlNode* k = tc->children; k; k = k->next) {
    const bool failure = named(k, "failure"), error = named(k, "error"), skipped = named(k, "skipped");
    if (failure || error || skipped) {
      c.status = failure ? CheckStatus::Failed : error ? CheckStatus::Error : CheckStatus::Skipped;
      c.message = hasProp(k, "message") ? prop(k, "message") : text(k);
      if (!skipped) c.detail = text(k);
      if (c.detail == c.message) c.detail.clear();
    } else if (named(k, "system-out")) {
      readCaseOutput(text(k), c);
    }
  }
  if (c.location.empty() && !prop(tc, "file").empty())
    c.location = prop(tc, "file") + (c.line > 0 ? ":" + std::to_string(c.line) : "");
  return c;
}

void readSuite(const xmlNode* suite, std::vector<ReportedScript>& out) {
  ReportedScript r;
  r.result.script = prop(suite, "name");
  r.result.seconds = number(prop(suite, "time"));
  bool haveExit = false;
  for (const xmlNode* k = suite->children; k; k = k->next) {
    if (named(k, "testsuite")) {
      readSuite(k, out);
    } else if (named(k, "properties")) {
      for (const xmlNode* p = k->children; p; p = p->next) {
        if (!named(p, "property")) continue;
        const std::string name = prop(p, "name"), value = prop(p, "value");
        if (name == "exit_code") {
          r.result.exitCode = std::atoi(value.c_str());
          haveExit = true;
        } else if (name == "shard") {
          std::sscanf(value.c_str(), "%d/%d", &r.shard.index, &r.shard.count);
        } else if (name == "suite_scripts") {
          r.shard.suiteScripts = static_cast<std::size_t>(std::strtoul(value.c_str(), nullptr, 10));
        }
      }
    } else if (named(k, "testcase")) {
      r.result.checks.push_back(readCase(k));
    } else if (named(k, "system-out")) {
      r.result.output = text(k);
    } else if (named(k, "system-err")) {
      r.result.errors = text(k);
    }
  }
  if (!haveExit) {
    const TestTotals t = totals({r.result});
    r.result.exitCode = t.errors ? 2 : t.failed ? 1 : 0;
  }
  if (!r.result.checks.empty() || haveExit) out.push_back(std::move(r));
}

}  // namespace

core::Result<std::vector<ReportedScript>> readJUnit(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return core::Error::input("cannot read the JUnit report '" + path + "'");
  // The first error is the one to show: later ones follow from it.
  struct FirstError {
    std::string message;
    int line = 0;
  } first;
  xmlSetStructuredErrorFunc(&first, [](void* ctx, xmlErrorPtr e) {
    auto* f = static_cast<FirstError*>(ctx);
    if (!f->message.empty() || !e || e->level < XML_ERR_ERROR) return;
    f->message = e->message ? e->message : "unreadable";
    f->line = e->line;
  });
  std::unique_ptr<xmlDoc, DocFree> doc(xmlReadFile(path.c_str(), nullptr, XML_PARSE_NONET));
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  if (!doc || !first.message.empty()) {
    std::string msg = first.message.empty() ? "unreadable" : first.message;
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    return core::Error::input(path + ":" + std::to_string(first.line) + ": not well-formed XML: " + msg);
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  std::vector<ReportedScript> out;
  if (root && named(root, "testsuites")) {
    for (const xmlNode* k = root->children; k; k = k->next)
      if (named(k, "testsuite")) readSuite(k, out);
  } else if (root && named(root, "testsuite")) {
    readSuite(root, out);
  } else {
    return core::Error::input(path + ": not a JUnit report (the root element is <" +
                              std::string(root ? reinterpret_cast<const char*>(root->name) : "") +
                              ">, not <testsuites> or <testsuite>)");
  }
  return out;
}

}  // namespace knot::app
