#include "svg_check.hpp"

#include <expat.h>

#include <fstream>
#include <iterator>
#include <memory>

#include "test_support/read_file.hpp"

namespace rotavg::render_test {
namespace {

void XMLCALL on_start(void* user_data, const XML_Char* name, const XML_Char**) {
  auto* root = static_cast<std::string*>(user_data);
  if (root->empty()) *root = name;
}

}  // namespace

::testing::AssertionResult well_formed_xml(const std::string& bytes) {
  std::unique_ptr<XML_ParserStruct, decltype(&XML_ParserFree)> parser(XML_ParserCreate(nullptr),
                                                                      &XML_ParserFree);
  if (!parser) return ::testing::AssertionFailure() << "expat: cannot create a parser";
  std::string root;
  XML_SetUserData(parser.get(), &root);
  XML_SetStartElementHandler(parser.get(), &on_start);
  if (XML_Parse(parser.get(), bytes.data(), int(bytes.size()), XML_TRUE) != XML_STATUS_OK) {
    return ::testing::AssertionFailure()
           << "not well-formed XML: " << XML_ErrorString(XML_GetErrorCode(parser.get()))
           << " at line " << XML_GetCurrentLineNumber(parser.get()) << ", column "
           << XML_GetCurrentColumnNumber(parser.get());
  }
  if (root != "svg") return ::testing::AssertionFailure() << "root element is <" << root << ">";
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult well_formed_svg_file(const std::string& path) {
  if (!std::ifstream(path, std::ios::binary))
    return ::testing::AssertionFailure() << "cannot read " << path;
  const std::string bytes = rotavg::test_support::read_file(path);
  auto result = well_formed_xml(bytes);
  if (!result) return ::testing::AssertionFailure() << path << ": " << result.message();
  return result;
}

}  // namespace rotavg::render_test
