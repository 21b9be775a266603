#include "app/testing/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/markup.hpp"
#include "render/image.hpp"

namespace knot::app {

namespace fs = std::filesystem;

namespace {

std::string esc(const std::string& s) { return core::escapeMarkup(s); }

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return out;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

// A PNG read for embedding, with its size from the IHDR chunk.
struct Png {
  std::string path;
  std::string bytes;
  int width = 0, height = 0;
  bool ok() const { return width > 0 && height > 0; }
  // The width to show it at: small frames twice as large, pixels kept sharp.
  int shownWidth() const { return width <= 400 ? width * 2 : width; }
  int shownHeight() const { return width <= 400 ? height * 2 : height; }
};

Png loadPng(const std::string& path) {
  Png p;
  p.path = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) return p;
  std::stringstream ss;
  ss << in.rdbuf();
  p.bytes = ss.str();
  const std::string& b = p.bytes;
  if (b.size() < 24 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return p;
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(b[at]) << 24) | (static_cast<unsigned char>(b[at + 1]) << 16) |
           (static_cast<unsigned char>(b[at + 2]) << 8) | static_cast<unsigned char>(b[at + 3]);
  };
  p.width = static_cast<int>(be32(16));
  p.height = static_cast<int>(be32(20));
  return p;
}

// A figure with a caption, at most 360 pixels wide; `id` lets the comparison reuse the
// image without embedding it twice.
std::string figure(const Png& png, const std::string& caption, const std::string& id) {
  const int w = png.ok() ? std::min(png.width, 360) : 240, hgt = png.ok() ? png.height * w / png.width : 0;
  std::string h =
      "<figure style=\"width:" + std::to_string(w) + "px\"><figcaption>" + esc(caption) + "</figcaption>";
  if (!png.ok()) {
    h += "<div class=\"missing\">image not found: " + esc(png.path) + "</div>";
  } else {
    h += "<img id=\"" + id + "\" width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(hgt) +
         "\" alt=\"" + esc(caption) + "\" title=\"" + esc(png.path) + "\" src=\"data:image/png;base64," +
         base64(png.bytes) + "\">";
  }
  return h + "<a class=\"path\">" + esc(png.path) + "</a></figure>";
}

// The slider and blink view of expected against actual, drawn from the figures' images.
std::string comparison(const Png& expected, const Png& actual, const std::string& id) {
  if (!expected.ok() || !actual.ok() || expected.width != actual.width || expected.height != actual.height)
    return {};
  const std::string size = "width:" + std::to_string(actual.shownWidth()) +
                           "px;aspect-ratio:" + std::to_string(actual.width) + " / " +
                           std::to_string(actual.height);
  return "<div class=\"compare\" data-expected=\"" + id + "-expected\" data-actual=\"" + id +
         "-actual\"><div class=\"controls\"><span class=\"label\">expected</span>"
         "<input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"split between expected and "
         "actual\">"
         "<span class=\"label\">actual</span><button type=\"button\" class=\"blink\">blink</button>"
         "<span class=\"showing\"></span></div><div class=\"stage" +
         std::string(actual.width <= 400 ? " px" : "") + "\" style=\"" + size +
         "\"><img class=\"under\" alt=\"expected\"><img class=\"over\" alt=\"actual\"><div "
         "class=\"split\"></div>"
         "</div></div>";
}

std::string figuresTable(const CheckResult& c) {
  std::string h = "<table class=\"figures\">";
  auto row = [&](const std::string& k, const std::string& v, const std::string& cls = {}) {
    if (!v.empty())
      h += "<tr><th>" + k + "</th><td" + (cls.empty() ? "" : " class=\"" + cls + "\"") + ">" + esc(v) +
           "</td></tr>";
  };
  row("measured", c.measured);
  row("allowed", c.allowed);
  row("golden", c.golden, "mono");
  // The files written are shown as figures below; the other notes say why it differs.
  for (const std::string& n : c.notes)
    if (n.rfind("wrote ", 0) != 0) row("note", n);
  return h + "</table>";
}

std::string updateBlock(const CheckResult& c) {
  if (c.update.empty()) return {};
  const bool missing = !c.candidate.empty();
  return "<div class=\"update\"><span>" +
         std::string(
             missing ? "Accept this image as the new golden (writes the missing goldens of the script):"
                     : "Accept the actual image as the golden (rewrites the script's goldens that differ):") +
         "</span><code>" + esc(c.update) + "</code><button type=\"button\" class=\"copy\" data-text=\"" +
         esc(c.update) + "\">copy</button></div>";
}

std::string anchor(const ScriptResult& s, std::size_t i) {
  std::string a;
  for (char c : s.script) a += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return a + "-" + std::to_string(i);
}

// A line of the header's list of failures and errors, linking to its article.
std::string indexEntry(const ScriptResult& s, const CheckResult& c, std::size_t i) {
  return "<li><a href=\"#" + anchor(s, i) + "\"><span class=\"badge " + checkStatusName(c.status) + "\">" +
         checkStatusName(c.status) + "</span> <span class=\"name\">" + esc(c.name) +
         "</span> <span class=\"where\">" + esc(c.location.empty() ? s.script : c.location) +
         "</span></a></li>";
}

std::string failureArticle(const ScriptResult& s, const CheckResult& c, std::size_t i) {
  const std::string id = anchor(s, i);
  const bool error = c.status == CheckStatus::Error;
  std::string h =
      "<article class=\"check " + std::string(checkStatusName(c.status)) + "\" id=\"" + id + "\">";
  h += "<h3><span class=\"badge " + std::string(checkStatusName(c.status)) + "\">" +
       checkStatusName(c.status) + "</span><span class=\"name\">" + esc(c.name) +
       "</span><span class=\"where\">" + esc(c.location.empty() ? s.script : c.location) + "</span></h3>";
  h += "<p class=\"message\">" + esc(c.message) + "</p>";
  if (c.kind == CheckKind::Golden) {
    h += figuresTable(c);
    if (!c.expected.empty() || !c.actual.empty()) {
      const Png expected = loadPng(c.expected), actual = loadPng(c.actual), diff = loadPng(c.diff);
      h += comparison(expected, actual, id);
      h += "<div class=\"images\">" + figure(expected, "expected", id + "-expected") +
           figure(actual, "actual", id + "-actual") +
           figure(diff, "diff (differences in red)", id + "-diff") + "</div>";
    } else if (!c.candidate.empty()) {
      const Png candidate = loadPng(c.candidate);
      h += "<div class=\"images\"><figure style=\"width:" +
           std::to_string(candidate.ok() ? candidate.shownWidth() : 240) +
           "px\"><figcaption>candidate (no golden yet)</figcaption>";
      if (candidate.ok())
        h += "<img class=\"" + std::string(candidate.width <= 400 ? "px" : "") + "\" width=\"" +
             std::to_string(candidate.shownWidth()) + "\" height=\"" +
             std::to_string(candidate.shownHeight()) + "\" alt=\"candidate\" src=\"data:image/png;base64," +
             base64(candidate.bytes) + "\">";
      else
        h += "<div class=\"missing\">image not found: " + esc(candidate.path) + "</div>";
      h += "<a class=\"path\">" + esc(candidate.path) + "</a></figure></div>";
    }
    h += updateBlock(c);
  }
  // The diagnostic as `knotbench run` prints it: open for errors and values (it points into
  // the script), folded for goldens (the figures above say it all).
  if (!c.detail.empty())
    h += std::string("<details class=\"diagnostic\"") + (c.kind == CheckKind::Golden ? "" : " open") +
         "><summary>diagnostic</summary><pre>" + esc(c.detail) + "</pre></details>";
  if (error && (!s.errors.empty() || !s.output.empty())) {
    h += "<details class=\"output\"><summary>what the script printed</summary>";
    if (!s.output.empty()) h += "<pre>" + esc(s.output) + "</pre>";
    if (!s.errors.empty()) h += "<pre class=\"stderr\">" + esc(s.errors) + "</pre>";
    h += "</details>";
  }
  return h + "</article>";
}

const char* kStyle = R"(
:root{--failed:#c62828;--error:#e65100;--passed:#2e7d32;--skipped:#6b6b6b;--ink:#1d1d1f;--line:#d8d8dc;--soft:#f5f5f7}
*{box-sizing:border-box}
body{margin:0;font:15px/1.45 system-ui,-apple-system,"Segoe UI","DejaVu Sans",sans-serif;color:var(--ink);background:#fff}
header{padding:20px 32px 16px;border-bottom:1px solid var(--line);background:var(--soft)}
h1{margin:0 0 8px;font-size:22px}
.summary{display:flex;gap:8px;flex-wrap:wrap;margin:0}
.chip{padding:3px 12px;border-radius:14px;color:#fff;font-weight:600}
.chip.failed{background:var(--failed)}.chip.error{background:var(--error)}.chip.passed{background:var(--passed)}.chip.skipped{background:var(--skipped)}
.chip.zero{background:#e4e4e8;color:#55555a}
.meta{margin:10px 0 0;color:#55555a;font-size:13px}
ol.index{margin:10px 0 0;padding:0;list-style:none;font-size:13px;columns:2 420px}
ol.index li{margin:2px 0}
ol.index a{color:inherit;text-decoration:none}
ol.index a:hover .name{text-decoration:underline}
.meta code{font-size:12px}
main{padding:8px 32px 40px}
h2{font-size:18px;margin:26px 0 10px}
article.check{border:1px solid var(--line);border-left:6px solid var(--failed);border-radius:6px;padding:12px 18px 16px;margin:0 0 18px}
article.check.error{border-left-color:var(--error)}
h3{margin:0 0 6px;font-size:16px;display:flex;gap:10px;align-items:baseline;flex-wrap:wrap}
.badge{font-size:12px;text-transform:uppercase;letter-spacing:.04em;padding:1px 8px;border-radius:4px;color:#fff}
.badge.failed{background:var(--failed)}.badge.error{background:var(--error)}.badge.passed{background:var(--passed)}.badge.skipped{background:var(--skipped)}
.name{font-family:ui-monospace,"DejaVu Sans Mono",monospace}
.where{color:#55555a;font-size:13px;font-family:ui-monospace,"DejaVu Sans Mono",monospace}
.message{margin:4px 0 10px}
table.figures{border-collapse:collapse;margin:0 0 12px;font-size:14px}
table.figures th{text-align:left;color:#55555a;font-weight:600;padding:2px 14px 2px 0;vertical-align:top}
table.figures td{padding:2px 0}
.mono,code,pre{font-family:ui-monospace,"DejaVu Sans Mono",monospace}
.images{display:flex;gap:16px;flex-wrap:wrap;align-items:flex-start}
figure{margin:0}
figcaption{font-weight:600;font-size:13px;margin-bottom:4px}
figure img{display:block;border:1px solid var(--line);max-width:100%;height:auto;background:#fff}
img.px,.stage.px img{image-rendering:pixelated}
.path{display:block;font-size:11px;color:#77777c;margin-top:2px;word-break:break-all;font-family:ui-monospace,"DejaVu Sans Mono",monospace}
.missing{border:1px dashed var(--failed);color:var(--failed);padding:24px;font-size:13px}
.compare{display:none;margin:0 0 14px}
.js .compare{display:block}
.controls{display:flex;gap:10px;align-items:center;margin-bottom:6px;font-size:13px}
.controls input{width:240px}
.controls .label{color:#55555a}
.showing{font-weight:600}
.stage{position:relative;border:1px solid var(--line);max-width:100%;overflow:hidden}
.stage img{position:absolute;left:0;top:0;width:100%;height:100%}
.split{position:absolute;top:0;bottom:0;width:2px;margin-left:-1px;background:#ff2d95;box-shadow:0 0 0 1px #fff}
.stage.blinking .split{display:none}
button{font:inherit;font-size:13px;padding:2px 10px;border:1px solid #b8b8be;border-radius:4px;background:#fff;cursor:pointer}
.update{margin-top:12px;display:flex;gap:8px;align-items:center;flex-wrap:wrap;font-size:13px}
.update code{background:var(--soft);border:1px solid var(--line);border-radius:4px;padding:3px 8px}
pre{background:var(--soft);border:1px solid var(--line);border-radius:4px;padding:8px 10px;overflow:auto;font-size:12.5px;white-space:pre-wrap;word-break:break-word}
.diagnostic{margin-top:12px}
.diagnostic>summary{font-weight:normal;font-size:13px;color:#55555a}
details{margin:0 0 10px}
details>summary{cursor:pointer;font-weight:600}
details.folded>summary{font-size:18px;margin:26px 0 10px}
table.list{border-collapse:collapse;width:100%;font-size:13px}
table.list td,table.list th{border-top:1px solid var(--line);padding:4px 10px 4px 0;text-align:left;vertical-align:top}
table.list td.n{font-family:ui-monospace,"DejaVu Sans Mono",monospace}
.none{color:#55555a}
)";

const char* kScript = R"(
document.documentElement.classList.add('js');
document.querySelectorAll('.compare').forEach(function(c){
  var stage=c.querySelector('.stage'),under=stage.querySelector('.under'),over=stage.querySelector('.over');
  var split=stage.querySelector('.split'),range=c.querySelector('input'),blink=c.querySelector('.blink');
  var showing=c.querySelector('.showing'),timer=null;
  under.src=document.getElementById(c.dataset.expected).src;
  over.src=document.getElementById(c.dataset.actual).src;
  function slide(){over.style.visibility='';over.style.clipPath='inset(0 0 0 '+range.value+'%)';split.style.left=range.value+'%';showing.textContent='';}
  range.addEventListener('input',function(){if(timer){clearInterval(timer);timer=null;blink.textContent='blink';stage.classList.remove('blinking');}slide();});
  blink.addEventListener('click',function(){
    if(timer){clearInterval(timer);timer=null;blink.textContent='blink';stage.classList.remove('blinking');slide();return;}
    stage.classList.add('blinking');over.style.clipPath='none';blink.textContent='stop';
    var a=true;function flip(){a=!a;over.style.visibility=a?'':'hidden';showing.textContent=a?'actual':'expected';}
    flip();timer=setInterval(flip,600);
  });
  slide();
});
document.querySelectorAll('button.copy').forEach(function(b){
  b.addEventListener('click',function(){if(navigator.clipboard){navigator.clipboard.writeText(b.dataset.text).then(function(){b.textContent='copied';});}});
});
)";

std::string chip(std::size_t n, const char* what, const char* cls) {
  return "<span class=\"chip " + std::string(n ? cls : "zero") + "\">" + std::to_string(n) + " " + what +
         "</span>";
}

std::string listTable(const std::vector<std::pair<const ScriptResult*, const CheckResult*>>& rows) {
  std::string h = "<table class=\"list\"><tr><th>script</th><th>check</th><th>result</th><th>time</th></tr>";
  for (const auto& [s, c] : rows)
    h += "<tr><td class=\"n\">" + esc(c->location.empty() ? s->script : c->location) +
         "</td><td class=\"n\">" + esc(c->name) + "</td><td>" + esc(c->message) +
         (c->written.empty() ? "" : " (wrote " + esc(c->written) + ")") + "</td><td>" + seconds(c->seconds) +
         "</td></tr>";
  return h + "</table>";
}

}  // namespace

std::string htmlReport(const std::vector<ScriptResult>& scripts, const ReportContext& context) {
  const TestTotals t = totals(scripts);
  std::string failures, errors, index, errorIndex;
  std::vector<std::pair<const ScriptResult*, const CheckResult*>> passed, skipped;
  for (const ScriptResult& s : scripts) {
    for (std::size_t i = 0; i < s.checks.size(); ++i) {
      const CheckResult& c = s.checks[i];
      switch (c.status) {
        case CheckStatus::Failed:
          failures += failureArticle(s, c, i);
          index += indexEntry(s, c, i);
          break;
        case CheckStatus::Error:
          errors += failureArticle(s, c, i);
          errorIndex += indexEntry(s, c, i);
          break;
        case CheckStatus::Passed:
          passed.emplace_back(&s, &c);
          break;
        case CheckStatus::Skipped:
          skipped.emplace_back(&s, &c);
          break;
      }
    }
  }
  const std::string summary = summaryLine(t);
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width,initial-scale=1\">"
      "<title>knotbench test: " +
      esc(summary) + "</title><style>" + kStyle + "</style></head><body>\n";
  h += "<header><h1>knotbench test</h1><p class=\"summary\">" + chip(t.failed, "failed", "failed") +
       chip(t.errors, t.errors == 1 ? "error" : "errors", "error") + chip(t.passed, "passed", "passed") +
       chip(t.skipped, "skipped", "skipped") + "</p><p class=\"meta\">" + std::to_string(scripts.size()) +
       (scripts.size() == 1 ? " script" : " scripts") + ", " + std::to_string(t.tests()) + " checks";
  if (t.written) h += ", " + std::to_string(t.written) + " goldens written";
  if (!context.origin.empty()) h += " · " + esc(context.origin);
  if (!context.command.empty()) h += " · <code>" + esc(context.command) + "</code>";
  h += "</p>";
  if (!index.empty() || !errorIndex.empty()) h += "<ol class=\"index\">" + index + errorIndex + "</ol>";
  h += "</header>\n<main>\n";
  h += "<section id=\"failures\"><h2>Failures (" + std::to_string(t.failed) + ")</h2>" +
       (failures.empty() ? "<p class=\"none\">No check failed.</p>" : failures) + "</section>\n";
  if (!errors.empty())
    h += "<section id=\"errors\"><h2>Script errors (" + std::to_string(t.errors) + ")</h2>" + errors +
         "</section>\n";
  if (!skipped.empty())
    h += "<details class=\"folded\" id=\"skipped\"><summary>Skipped (" + std::to_string(skipped.size()) +
         ")</summary>" + listTable(skipped) + "</details>\n";
  h += "<details class=\"folded\" id=\"passed\"><summary>Passed (" + std::to_string(passed.size()) +
       ")</summary>" + listTable(passed) + "</details>\n";
  h += "</main><script>" + std::string(kScript) + "</script></body></html>\n";
  return h;
}

core::Result<void> writeHtmlReport(const std::string& path, const std::vector<ScriptResult>& scripts,
                                   const ReportContext& context) {
  if (auto ok = render::createParentFolders(path); !ok) return ok.error();
  return render::writeFileAtomic(path, htmlReport(scripts, context));
}

}  // namespace knot::app
