#pragma once
// Step 2 of maps/map_builder.h: first poses for the views and markers, grown outward from the
// anchor, good enough for the bundle adjustment to converge to the right minimum.

#include <waymark/maps/internal/map_build_problem.h>
#include <waymark/maps/map_pose.h>

namespace waymark::internal {

// Clears every placement, places the anchor at the identity and then, one view at a time:
// poses the unposed view that sees the most placed markers (solve_map_pose over those markers;
// of views that tie, the one whose clearest own pose of a placed marker is least ambiguous, so
// the first view, which rests on the anchor alone, is the one that sees it most clearly), then
// places every marker a posed view sees, again those placed before: each at the candidate pose
// (the two solutions of its own pose in every posed view) whose corners fit best, by the median
// RMS over all posed views that see it. Placing again is what undoes a flip: a marker placed
// from one view at the wrong solution of its ambiguity fits the next view that sees it badly.
// Last, every posed view is posed again from all placed markers. Markers left out are not
// placed; what stays unplaced or unposed is linked to the anchor by no chain of views.
void initialise_map(BuildProblem& problem, const MapPoseOptions& view_pose);

}  // namespace waymark::internal
