#include "design/method_choice.hpp"

#include <catch2/catch.hpp>

#include "design/design_file.hpp"
#include "spec/spec_json.hpp"
#include "test_support.hpp"

namespace tachopll {
namespace {

// Synthetic runs: three profiles with given mean relative errors per method. Known answers by
// hand from BuildMethodTable's rule: the PLL is built only when it beats the best microcontroller
// method on the same disc by more than kPllMustWinBy (10 %) of that method's score.
MethodResult Row(const std::string& method, int holes, double e, const std::string& fe = "", bool chosen = false) {
  MethodResult m;
  m.method = method;
  m.holes = holes;
  m.front_end = fe;
  m.chosen = chosen;
  m.metrics.mean_relative_error = e;
  m.metrics.rmse_m_s = e;
  return m;
}

std::vector<ScenarioResult> Runs(double pll2x, double pll1x, double t_full, double t_last, double m_fine) {
  std::vector<ScenarioResult> runs;
  for (const char* p : {"square", "triangle", "chirp"}) {
    ScenarioResult r;
    r.profile = p;
    r.pll_method = Row("PLL", 38, pll2x, "2x", true);
    r.other_plls.push_back(Row("PLL", 38, pll1x, "1x"));
    r.baselines = {Row("M", 38, 0.77), Row("T", 38, t_full), Row("T-last", 38, t_last), Row("MT", 38, 0.02),
                   Row("M", 4096, m_fine)};
    runs.push_back(r);
  }
  return runs;
}

const Spec& Pioneer() {
  static const Spec s = LoadSpecFile(test::SourcePath("designs/pioneer-2dx.json"));
  return s;
}

}  // namespace

TEST_CASE("Method table: the PLL is built when it beats the best capture by more than 10 %") {
  // PLL 2x 0.010 against T full cycle 0.0115: 0.010 < 0.0115/1.1 = 0.01045, so the board wins.
  const MethodTable t = BuildMethodTable(Pioneer(), Runs(0.010, 0.014, 0.0115, 0.013, 0.001),
                                         {{"2x", 54}, {"1x", 50}}, {{"2x", 7}, {"1x", 6}}, 1e6, 1);
  REQUIRE(t.rows.size() == 7);
  CHECK(t.rows[0].method == "PLL");
  CHECK(t.rows[0].chosen);
  CHECK(t.rows[0].parts == 54);
  CHECK(t.rows[1].front_end == "1x");
  CHECK(t.rows[1].parts == 50);
  CHECK_FALSE(t.capture_wins);
  CHECK(t.recommended == "PLL 2x");
  // 0.0115/0.010 − 1 = 15 % (the rule's own base: capture > 1.1 × PLL).
  CHECK(t.reason.find("the best microcontroller method, T (full cycle), is 15 % higher") != std::string::npos);
  CHECK(t.reason.find("counts the encoder's edges for odometry") != std::string::npos);
  // The 4096-line M row (0.1 %) is far better but another encoder: a reference, not a choice.
  const MethodRow& fine = t.rows.back();
  CHECK(fine.holes == 4096);
  CHECK_FALSE(fine.same_disc);
  CHECK(fine.cost_class == "a 4096-line encoder");
}

TEST_CASE("Method table: the PLL recommended is the built front end, even where another front end scores lower") {
  // The built 2x reads 0.0100, the 1x shown beside it 0.0095 (the designer chose 2x on its whole
  // objective). The recommendation is the board whose BOM and netlist the design writes: PLL 2x,
  // measured against T's 0.0115 (15 % higher).
  const MethodTable t = BuildMethodTable(Pioneer(), Runs(0.010, 0.0095, 0.0115, 0.013, 0.001),
                                         {{"2x", 54}, {"1x", 50}}, {{"2x", 7}, {"1x", 6}}, 1e6, 1);
  CHECK_FALSE(t.capture_wins);
  CHECK(t.recommended == "PLL 2x");
  CHECK(t.reason.find("is 15 % higher") != std::string::npos);
  CHECK(t.reason.find("The PLL 1x reads these profiles at 0.950 %") != std::string::npos);
}

TEST_CASE("Method table: a capture within 10 % of the PLL wins, the last interval is shown but never recommended") {
  // T full cycle 0.0105 against PLL 2x 0.010: 5 % higher, inside the 10 % margin. T last interval
  // 0.009 is lower still but rests on the duty being exactly ½.
  const MethodTable t = BuildMethodTable(Pioneer(), Runs(0.010, 0.014, 0.0105, 0.009, 0.001),
                                         {{"2x", 54}, {"1x", 50}}, {{"2x", 7}, {"1x", 6}}, 1e6, 1);
  CHECK(t.capture_wins);
  CHECK(t.recommended == "T (full cycle)");
  CHECK(t.reason.find("Before building this board: a microcontroller capture wins") != std::string::npos);
  CHECK(t.reason.find("5 % higher, inside the 10 %") != std::string::npos);
  CHECK(t.reason.find("with 3 parts instead of 54") != std::string::npos);
  // The Pioneer's disc at 1.6 m/s: 2 · 38/(π · 0.185 m) · 1.6 = 209 edges/s, no DMA note.
  CHECK(t.edge_rate_hz == Approx(2 * 38 / (kPi * 0.185) * 1.6).epsilon(1e-3));
  CHECK(t.reason.find("DMA") == std::string::npos);
}

TEST_CASE("Method table: an unlocked PLL is never recommended") {
  std::vector<ScenarioResult> runs = Runs(0.001, 0.014, 0.0125, 0.013, 0.001);
  runs[1].pll_method.locked = false;  // 2x slips on the triangle
  const MethodTable t = BuildMethodTable(Pioneer(), runs, {}, {}, 1e6, 1);
  // 1x (0.014) against T full cycle (0.0125): the capture is 11 % lower and wins.
  CHECK(t.capture_wins);
  CHECK(t.recommended == "T (full cycle)");
  CHECK(t.reason.find("for the PLL 1x (11 % lower)") != std::string::npos);
}

}  // namespace tachopll
