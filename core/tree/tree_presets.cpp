#include "core/tree/tree_presets.hpp"

namespace ink {

namespace {

// ABOP fig. 2.8a: ternary branching, segments that lengthen and thicken as they age, bent by
// gravity. Lengths in tree px (ABOP's own units).
constexpr std::string_view kDeciduous = R"(# A deciduous tree: ternary branching bent by gravity (ABOP fig. 2.8a)
define d1 = 94.74    # divergence angle 1
define d2 = 132.63   # divergence angle 2
define a = 18.95     # branching angle
define lr = 1.109    # elongation rate
define vr = 1.732    # width increase rate
depth: 6
tropism: 0, 1, 0, 0.22
axiom: !(1) F(200) /(45) A
p1: A -> !(vr) F(50) [ &(a) F(50) A ] /(d1) [ &(a) F(50) A ] /(d2) [ &(a) F(50) A ]
p2: F(l) -> F(l * lr)
p3: !(w) -> !(w * vr)
)";

// ABOP fig. 2.6a: Honda's monopodial tree, a straight trunk with laterals around it at the
// golden divergence angle. The trunk's first length is ABOP's 1 scaled to 100 px.
constexpr std::string_view kPine = R"(# A pine: Honda's monopodial tree (ABOP fig. 2.6a)
define r1 = 0.9     # contraction ratio of the trunk
define r2 = 0.6     # contraction ratio of the branches
define a0 = 45      # branching angle from the trunk
define a2 = 45      # branching angle of the lateral axes
define d = 137.5    # divergence angle
define wr = 0.707   # width decrease rate
depth: 10
axiom: A(100, 10)
p1: A(l, w) -> !(w) F(l) [ &(a0) B(l * r2, w * wr) ] /(d) A(l * r1, w * wr)
p2: B(l, w) -> !(w) F(l) [ -(a2) $ C(l * r2, w * wr) ] C(l * r1, w * wr)
p3: C(l, w) -> !(w) F(l) [ +(a2) $ B(l * r2, w * wr) ] B(l * r1, w * wr)
)";

// The same system with parameters of ours: many short tiers, set nearly level and drooping
// under gravity, laterals that stop growing below 5 px (a condition on their length).
constexpr std::string_view kSpruce = R"(# A spruce: Honda's monopodial tree (ABOP fig. 2.6), level tiers that droop
define r1 = 0.9      # contraction ratio of the trunk
define r2 = 0.5      # contraction ratio of the branches
define a0 = 70       # branching angle from the trunk: nearly level
define a2 = 40       # branching angle of the lateral axes
define d = 137.5     # divergence angle
define wr = 0.85     # width decrease rate
define shortest = 5  # laterals shorter than this stop growing
depth: 18
tropism: 0, 1, 0, 0.1
axiom: A(50, 10)
p1: A(l, w) -> !(w) F(l) [ &(a0) B(l * 0.8, w * wr) ] /(d) A(l * r1, w * wr)
p2: B(l, w) : l >= shortest -> !(w) F(l) [ -(a2) $ C(l * r2, w * wr) ] C(l * r1, w * wr)
p3: C(l, w) : l >= shortest -> !(w) F(l) [ +(a2) $ B(l * r2, w * wr) ] B(l * r1, w * wr)
)";

// ABOP fig. 2.7's system: Aono and Kunii's sympodial tree, every axis ending in a fork of a
// longer and a shorter branch. Angles of ours (20 and 50 degrees): an uneven, spreading crown.
constexpr std::string_view kOak = R"(# An oak: Aono and Kunii's sympodial tree (ABOP fig. 2.7), uneven spreading forks
define r1 = 0.9     # contraction ratio 1
define r2 = 0.8     # contraction ratio 2
define a1 = 20      # branching angle 1
define a2 = 50      # branching angle 2
define wr = 0.707   # width decrease rate
depth: 10
axiom: A(100, 10)
p1: A(l, w) -> !(w) F(l) [ &(a1) B(l * r1, w * wr) ] /(180) [ &(a2) B(l * r2, w * wr) ]
p2: B(l, w) -> !(w) F(l) [ +(a1) $ B(l * r1, w * wr) ] [ -(a2) $ B(l * r2, w * wr) ]
)";

// ABOP fig. 1.25 without its leaf polygons (p4): the leaves L stay in the string as a mark and
// the foliage is the animator's. ' (a colour step in ABOP) means nothing here.
constexpr std::string_view kBush = R"(# A bush (ABOP fig. 1.25); its leaves are the foliage the animator draws
angle: 22.5
step: 12
width: 6
taper: 0.7
depth: 7
axiom: A
p1: A -> [ & F L ! A ] ///// ' [ & F L ! A ] /////// ' [ & F L ! A ]
p2: F -> S ///// F
p3: S -> F L
)";

constexpr TreePreset kPresets[] = {
    {"deciduous", "Deciduous tree", "ABOP fig. 2.8a (ternary branching with tropism)", kDeciduous},
    {"pine", "Pine", "ABOP fig. 2.6a (Honda's monopodial tree)", kPine},
    {"spruce", "Spruce", "ABOP fig. 2.6's system (Honda), parameters and a length condition of ours", kSpruce},
    {"oak", "Oak", "ABOP fig. 2.7's system (Aono and Kunii's sympodial tree), angles of ours", kOak},
    {"bush", "Bush", "ABOP fig. 1.25 without its leaf polygons", kBush},
};

}  // namespace

std::span<const TreePreset> treePresets() { return kPresets; }

const TreePreset* treePreset(std::string_view id) {
  for (const TreePreset& p : kPresets)
    if (p.id == id) return &p;
  return nullptr;
}

}  // namespace ink
