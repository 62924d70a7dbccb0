#pragma once
// Widths by age (dissertation 8.4.2): a branch of age l starts at width w_l and ends at
// w_(l-1), so every branch narrows towards its tip and the oldest child of a branch starts as
// wide as its parent ends. The widths run from the tips' w_0 to the trunk's base w_A (A the
// oldest age) along a power law, so any tree, however many generations deep, gets the trunk
// and tip widths asked for.
namespace ink {

struct AgeWidths {
  double tip = 1;       // w_0, tree px
  double trunk = 12;    // w_A at the base of the oldest branch
  double exponent = 1;  // 1: widths grow evenly with age; above 1 they stay thin longer
  bool operator==(const AgeWidths&) const = default;
};

/// w_age for a tree whose oldest branch has age `oldest` (ages outside 0..oldest are clamped).
double ageWidth(int age, int oldest, const AgeWidths& widths);

}  // namespace ink
