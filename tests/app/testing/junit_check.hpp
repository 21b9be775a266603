#pragma once
// Validates a JUnit report: against tests/app/testing/junit.xsd with libxml2's schema
// validator, then the counts the schema cannot check (each <testsuite>'s and the root's
// tests, failures, errors and skipped against the <testcase>s they hold).

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlschemas.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace knot::test {

namespace detail {

inline void collectSchemaError(void* ctx, const char* fmt, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  *static_cast<std::string*>(ctx) += buf;
}

inline bool isElement(const xmlNode* n, const char* name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

inline long attrNumber(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return -1;
  const long x = std::strtol(reinterpret_cast<const char*>(v), nullptr, 10);
  xmlFree(v);
  return x;
}

}  // namespace detail

// "" if the report at `path` is valid, else what is wrong with it.
inline std::string junitProblems(const std::string& path) {
  std::string errors;
  const std::string xsd = std::string(KNOT_SOURCE_DIR) + "/tests/app/testing/junit.xsd";
  xmlSchemaParserCtxtPtr pc = xmlSchemaNewParserCtxt(xsd.c_str());
  xmlSchemaSetParserErrors(pc, detail::collectSchemaError, detail::collectSchemaError, &errors);
  xmlSchemaPtr schema = xmlSchemaParse(pc);
  xmlSchemaFreeParserCtxt(pc);
  if (!schema) return "cannot read the schema " + xsd + ": " + errors;
  xmlDocPtr doc = xmlReadFile(path.c_str(), nullptr, XML_PARSE_NONET);
  if (!doc) {
    xmlSchemaFree(schema);
    return "not well-formed XML: " + path;
  }
  xmlSchemaValidCtxtPtr vc = xmlSchemaNewValidCtxt(schema);
  xmlSchemaSetValidErrors(vc, detail::collectSchemaError, detail::collectSchemaError, &errors);
  const int rc = xmlSchemaValidateDoc(vc, doc);
  xmlSchemaFreeValidCtxt(vc);
  xmlSchemaFree(schema);
  if (rc != 0) {
    xmlFreeDoc(doc);
    return "invalid against junit.xsd: " + errors;
  }
  long all[3] = {0, 0, 0};
  const xmlNode* root = xmlDocGetRootElement(doc);
  for (const xmlNode* s = root->children; s; s = s->next) {
    if (!detail::isElement(s, "testsuite")) continue;
    long tests = 0, failures = 0, errs = 0, skipped = 0;
    for (const xmlNode* c = s->children; c; c = c->next) {
      if (!detail::isElement(c, "testcase")) continue;
      ++tests;
      for (const xmlNode* o = c->children; o; o = o->next) {
        failures += detail::isElement(o, "failure");
        errs += detail::isElement(o, "error");
        skipped += detail::isElement(o, "skipped");
      }
    }
    if (detail::attrNumber(s, "tests") != tests || detail::attrNumber(s, "failures") != failures ||
        detail::attrNumber(s, "errors") != errs || detail::attrNumber(s, "skipped") != skipped)
      errors += "a testsuite's counts disagree with its testcases; ";
    all[0] += tests;
    all[1] += failures;
    all[2] += errs;
  }
  if (detail::attrNumber(root, "tests") != all[0] || detail::attrNumber(root, "failures") != all[1] ||
      detail::attrNumber(root, "errors") != all[2])
    errors += "the testsuites' counts disagree with the testcases; ";
  xmlFreeDoc(doc);
  return errors;
}

}  // namespace knot::test
