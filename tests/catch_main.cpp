#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "sim/heap_tuning.hpp"

int main(int argc, char** argv) {
  tachopll::KeepLargeBlocksInHeap();  // as the CLI runs (src/cli/main.cpp)
  return Catch::Session().run(argc, argv);
}
