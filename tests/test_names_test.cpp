// catch_discover_tests hands each test case's name to ctest, which splits a name at ';': such a
// test is registered under a name that matches nothing, and ctest reports it passed without
// running it (five were, until stop 25). '[' and ']' are kept out too (Catch reads them as tags).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "test_support.hpp"

TEST_CASE("No test name holds a character ctest cannot pass to Catch") {
  // The macro's name is spelt in two pieces so that this file's pattern is not itself a match.
  const std::regex declaration(std::string("TEST_") + R"re(CASE\("([^"]*)")re");
  int names = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(tachopll::test::SourcePath("tests"))) {
    if (entry.path().extension() != ".cpp") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    for (std::sregex_iterator it(s.begin(), s.end(), declaration), end; it != end; ++it) {
      const std::string name = (*it)[1];
      ++names;
      INFO(entry.path().filename().string() << ": " << name);
      CHECK(name.find_first_of(";[]") == std::string::npos);
    }
  }
  CHECK(names > 200);
}
