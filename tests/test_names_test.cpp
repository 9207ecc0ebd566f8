// catch_discover_tests hands each TEST_CASE name to ctest, which splits a name at ';' and reads
// '[' and ']' as Catch tags: such a test is registered under a name that matches nothing, and
// ctest reports it passed without running it (five were, until stop 25). No name may hold them.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "test_support.hpp"

TEST_CASE("No test name holds a character ctest cannot pass to Catch") {
  const std::regex test_case(R"re(TEST_CASE\("([^"]*)")re");
  int names = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(tachopll::test::SourcePath("tests"))) {
    if (entry.path().extension() != ".cpp") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    for (std::sregex_iterator it(s.begin(), s.end(), test_case), end; it != end; ++it) {
      const std::string name = (*it)[1];
      if (entry.path().filename() == "test_names_test.cpp") continue;
      ++names;
      INFO(entry.path().filename().string() << ": " << name);
      CHECK(name.find_first_of(";[]") == std::string::npos);
    }
  }
  CHECK(names > 200);
}
