#pragma once

#include <vector>

#include "sim/encoder.hpp"

namespace tachopll {

/// The direction flip-flop (CD4013B, clocked by Ā = U5A's output, D = B̄): at each falling edge of
/// channel A it stores B's level, and DIR = Q̄ is high forward. Forward (s increasing) B lags A by
/// a quarter cycle, so A falls (at φ = m + duty) inside B's high half; backward A's falling edge
/// comes where it entered the hole (φ = m), inside B's low half. The margin is a quarter cycle
/// less the A/B phase error and the duty's departure from ½.
///
/// Semantics: DIR(t) uses the A falling edges at or before t (right-continuous); before the first
/// one DIR is forward; B's level at an instant is the one after its last edge at or before it
/// (before its first edge, the opposite of that edge).
std::vector<bool> ForwardFlags(const std::vector<EncoderEdge>& a, const std::vector<EncoderEdge>& b,
                               const std::vector<double>& times);

}  // namespace tachopll
