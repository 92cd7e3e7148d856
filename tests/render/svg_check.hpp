// Every SVG a test writes must be well-formed XML: parsed here with expat
// (strict XML 1.0: encoding, characters, nesting, entities).
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace rotavg::render_test {

// Success, or the parser's message with line and column.
::testing::AssertionResult well_formed_xml(const std::string& bytes);
::testing::AssertionResult well_formed_svg_file(const std::string& path);

}  // namespace rotavg::render_test
