#pragma once

#include "model/ballgraph.h"

#include <cstdint>

namespace nereid::test {

/// Options for random graphs.
struct RandomGraphOptions
{
    int balls = 50;
    bool animate = true; ///< make roughly half the angles animated
    double minRadius = 0.1;
    double maxRadius = 2.0;
};

/// A random valid graph of every kind of ball (not necessarily collision-free), from \a seed.
BallGraph randomGraph(std::uint32_t seed, const RandomGraphOptions &options = {});

/// A random collision-free creature grown with the model's own add/insert/triplet/quadruplet
/// edits (each checked by the scene, so every kept step is collision-free at frame 0).
BallGraph randomCreature(std::uint32_t seed, int balls);

/// A chain of \a length Ball1s below one root, with every angle animated when \a animate.
BallGraph chain(int length, bool animate);

/// A straight, unanimated chain of \a n Ball1s on a unit root, radius shrinking by 0.04 a ball.
BallGraph taperedChain(int n);

/// How forest() lays its chains out.
struct ForestOptions
{
    double spacing = 4;   ///< distance between neighbouring roots on the grid
    double bend = 0;      ///< theta1 of every ball above a chain's first (degrees)
    bool animate = false; ///< theta2 swings ±4° with a 48-frame cycle
};

/// \a roots roots on a square grid in the z = 0 plane, each carrying a chain of \a length balls
/// rising along z: a big collision-free model where one edit moves only part of one chain.
BallGraph forest(int roots, int length, const ForestOptions &options = {});

} // namespace nereid::test
