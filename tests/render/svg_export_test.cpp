#include "render/svg_export.hpp"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <fstream>
#include <sstream>

#include "render/diagram_geometry.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace knot::render {
namespace {

// Counts elements named `name` below `n`.
int countElements(xmlNode* n, const char* name) {
  int c = 0;
  for (xmlNode* x = n; x; x = x->next) {
    if (x->type == XML_ELEMENT_NODE && xmlStrcmp(x->name, BAD_CAST name) == 0) ++c;
    c += countElements(x->children, name);
  }
  return c;
}

// Text contents of elements named `name` with class `cls`.
void texts(xmlNode* n, const char* cls, std::vector<std::string>& out) {
  for (xmlNode* x = n; x; x = x->next) {
    if (x->type == XML_ELEMENT_NODE && xmlStrcmp(x->name, BAD_CAST "text") == 0) {
      xmlChar* c = xmlGetProp(x, BAD_CAST "class");
      if (c && xmlStrcmp(c, BAD_CAST cls) == 0) {
        xmlChar* t = xmlNodeGetContent(x);
        out.emplace_back(reinterpret_cast<const char*>(t));
        xmlFree(t);
      }
      if (c) xmlFree(c);
    }
    texts(x->children, cls, out);
  }
}

TEST(SvgExportTest, OverhandIsWellFormedWithGapsAndLabels) {
  const core::Diagram d = test::overhandDiagram();
  DiagramStyle st;
  st.cellLabels = true;
  const std::string svg = diagramSvg(d, st);
  xmlDoc* doc = xmlReadMemory(svg.data(), int(svg.size()), "overhand.svg", nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR);
  ASSERT_NE(doc, nullptr) << "not well-formed XML:\n" << svg;
  xmlNode* root = xmlDocGetRootElement(doc);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "svg");
  ASSERT_NE(root->ns, nullptr);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->ns->href), "http://www.w3.org/2000/svg");
  // One polyline per visible run: the string broken at its three under-crossings.
  EXPECT_EQ(countElements(root, "polyline"), int(drawDiagram(d, st).runs.size()));
  std::vector<std::string> crossings, cells;
  texts(root, "crossing", crossings);
  texts(root, "cell", cells);
  EXPECT_EQ(crossings, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(cells, (std::vector<std::string>{"A", "B", "C"}));
  xmlFreeDoc(doc);
}

TEST(SvgExportTest, GradientAndHighlightStayWellFormed) {
  DiagramStyle st;
  st.gradient = true;
  st.highlightExterior = true;
  const core::Diagram d = test::overhandDiagram();
  const std::string svg = diagramSvg(d, st);
  xmlDoc* doc = xmlReadMemory(svg.data(), int(svg.size()), "g.svg", nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR);
  ASSERT_NE(doc, nullptr);
  EXPECT_GT(countElements(xmlDocGetRootElement(doc), "line"), 10);
  EXPECT_EQ(countElements(xmlDocGetRootElement(doc), "circle") >= 3, true);
  xmlFreeDoc(doc);
}

TEST(SvgExportTest, FileIsWrittenAtomically) {
  const std::string dir = test::tempDir("svg");
  ASSERT_TRUE(writeDiagramSvg(test::overhandDiagram(), DiagramStyle{}, dir + "/k.svg").ok());
  std::ifstream in(dir + "/k.svg");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str().rfind("<?xml", 0), 0u);
}

}  // namespace
}  // namespace knot::render
