// schematic.svg is legible: no two texts overlap, no wire runs through a text, every part is
// named with its value, whatever the front end and readout (checked on the drawing's record of
// what it placed; tests/report/... screenshots are looked at by hand, see the README).
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

#include "chips/chip_library.hpp"
#include "report/schematic_svg.hpp"
#include "sample_design.hpp"
#include "test_support.hpp"

using namespace tachopll;

namespace {

const DesignResult& Design(const std::string& sample, const std::string& front_end = "") {
  if (front_end != "4x") return test::SampleDesign(sample);
  return test::SampleDesign(sample, "4x", [](Spec& s) { s.pll.front_end = FrontEnd::k4x; });
}

bool Overlap(const SchematicText& a, const SchematicText& b) {
  return a.x0 < b.x1 - 0.5 && b.x0 < a.x1 - 0.5 && a.y0 < b.y1 - 0.5 && b.y0 < a.y1 - 0.5;
}

// Does the axis-parallel wire pass through the text's box (shrunk by 1 px)?
bool Crosses(const SchematicWire& w, const SchematicText& t) {
  const double x0 = std::min(w.x0, w.x1), x1 = std::max(w.x0, w.x1);
  const double y0 = std::min(w.y0, w.y1), y1 = std::max(w.y0, w.y1);
  return x0 < t.x1 - 1 && t.x0 + 1 < x1 + 1e-9 && y0 < t.y1 - 1 && t.y0 + 1 < y1 + 1e-9 &&
         (x1 - x0 > 0 || (w.x0 > t.x0 + 1 && w.x0 < t.x1 - 1)) && (y1 - y0 > 0 || (w.y0 > t.y0 + 1 && w.y0 < t.y1 - 1));
}

void CheckLegible(const Board& b, const SchematicDrawing& d) {
  for (size_t i = 0; i < d.texts.size(); ++i) {
    for (size_t j = i + 1; j < d.texts.size(); ++j) {
      INFO("'" << d.texts[i].text << "' and '" << d.texts[j].text << "'");
      CHECK_FALSE(Overlap(d.texts[i], d.texts[j]));
    }
    for (const SchematicWire& w : d.wires) {
      INFO("'" << d.texts[i].text << "' and the wire " << w.x0 << "," << w.y0 << " - " << w.x1 << "," << w.y1);
      CHECK_FALSE(Crosses(w, d.texts[i]));
    }
    CHECK(d.texts[i].x0 >= 0);
    CHECK(d.texts[i].x1 <= d.width);
    CHECK(d.texts[i].y1 <= d.height);
  }
  std::map<std::string, int> shown;
  for (const SchematicText& t : d.texts) ++shown[t.text];
  for (const BoardPart& p : b.parts) {
    if (p.ref.rfind("J", 0) == 0) continue;  // connectors are titled "J1 encoder", ...
    INFO(p.ref);
    CHECK(shown.count(p.ref) + shown.count(p.ref + "A") >= 1);  // U2 is drawn as its section U2A
    if (p.ref[0] == 'R' || p.ref[0] == 'C') CHECK(shown.count(p.value) == 1);
  }
}

}  // namespace

TEST_CASE("the Pioneer's schematic (2x doubler, trimmer, two buffers) is legible and names every part") {
  const Board b = BuildBoard(Design("pioneer-2dx"));
  const SchematicDrawing d = DrawSchematic(b, "Pioneer");
  CHECK(d.svg.find("<svg") == 0);
  CheckLegible(b, d);
}

TEST_CASE("the hobby kit's schematic (1x, no divider) is legible") {
  const Board b = BuildBoard(Design("hobby-2wd-20slot"));
  const SchematicDrawing d = DrawSchematic(b, "hobby");
  CheckLegible(b, d);
  // 1x: no XOR; U5B re-inverts A into JP1 (drawn as its section).
  CHECK(b.Find("U4") == nullptr);
  CHECK(std::count_if(d.texts.begin(), d.texts.end(), [](const SchematicText& t) { return t.text == "U5B"; }) == 1);
}

TEST_CASE("a 4x quadrature front end draws U5D and both XOR gates, legibly") {
  const Board b = BuildBoard(Design("quadrature-2wd", "4x"));
  REQUIRE(b.Find("U4") != nullptr);
  const SchematicDrawing d = DrawSchematic(b, "quadrature 4x");
  CheckLegible(b, d);
  int gates = 0;
  for (const SchematicText& t : d.texts) gates += t.text == "U5D" || t.text == "U4A" || t.text == "U4B" ? 1 : 0;
  CHECK(gates == 3);
}

TEST_CASE("a slot sensor's board draws its LED resistors and J1's LED pins, legibly") {
  // The two-channel robot at 4x with one IR LED per channel: R26 and R27 from VDD to LED_A and
  // LED_B, R21 and R23 the phototransistors' loads.
  const Board b = BuildBoard(test::SampleDesign("quadrature-2wd", "slot4x", [](Spec& s) {
    s.pll.front_end = FrontEnd::k4x;
    test::MakeSlotSensor(s, 2);
    s.encoder.sensor.switching_time = Second(2e-6);  // 8 µs is too slow for 4x at 0.5 m/s
  }));
  REQUIRE(b.Find("R26") != nullptr);
  REQUIRE(b.Find("R27") != nullptr);
  CHECK(b.Find("R27")->pins[1].net == "LED_B");
  const BoardPart* j1 = b.Find("J1");
  // A, its LED and ground first (a one-channel harness's pins), then B and its LED.
  REQUIRE(j1->pins.size() == 5);
  CHECK(j1->pins[0].net == "ENC_A");
  CHECK(j1->pins[1].net == "LED_A");
  CHECK(j1->pins[2].net == "GND");
  CHECK(j1->pins[3].net == "ENC_B");
  CHECK(j1->pins[4].net == "LED_B");
  const SchematicDrawing d = DrawSchematic(b, "slot 4x");
  CheckLegible(b, d);
}
