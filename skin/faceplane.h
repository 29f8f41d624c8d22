#pragma once

#include "skin/ballpivoting.h"

#include <Eigen/Core>

#include <vector>

namespace nereid {

// A face's plane, for a glance that spares trianglesIntersect() (meshchecks.h) most pairs of
// nearby faces: one face wholly on one side of the other's plane cannot cross it.
struct FacePlane
{
    Eigen::Vector3d normal; // (b - a) x (c - a), unnormalised
    bool wellShaped;        // the side-of-plane test can be trusted for it (see faceplane.cpp)
    FacePlane(const std::vector<Eigen::Vector3d> &points, const SkinFace &f);
};

// How many vertices f and g share; the first one in `first`, if given.
int sharedVertices(const SkinFace &f, const SkinFace &g, int *first = nullptr);

// Do faces f and g, with `shared` vertices in common, not cross by trianglesIntersect()'s account,
// as their planes show at a glance? False where the glance cannot tell.
bool apartByPlanes(const std::vector<Eigen::Vector3d> &points,
                   const SkinFace &f,
                   const FacePlane &pf,
                   const SkinFace &g,
                   const FacePlane &pg,
                   int shared);

} // namespace nereid
