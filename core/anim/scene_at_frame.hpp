#pragma once
// The scene as the timeline animates it at one frame, and each instance's channel coordinates.
#include <string>
#include <vector>

#include "core/anim/scene.hpp"
#include "core/anim/timeline.hpp"
#include "core/anim/track_property.hpp"
#include "core/anim/view_angles.hpp"
#include "core/model/model.hpp"

namespace ink {

/// `scene` with every animating track of `timeline` applied at `frame`. Tracks for unknown
/// objects, and camera tracks of properties the camera lacks, are ignored; an instance track of
/// a property outside the placement ("channel:<id>", or a higher level's) sets (or adds) the
/// instance's value of it; untracked properties keep the scene's values.
/// An instance with a motion path travels along it between its position keys
/// (core/anim/motion_path.hpp): its position.x and .y come from the path.
Scene sceneAtFrame(const Scene& scene, const Timeline& timeline, double frame);
/// The same into `out`, whose strings and arrays are reused: a player asking frame after frame
/// allocates nothing once warm (in wasm most value names are past the short-string size).
/// `out` is not `scene`.
void sceneAtFrameInto(const Scene& scene, const Timeline& timeline, double frame, Scene& out);

/// The places of `path`'s instance's position keys on it (motion_path.hpp pathPlaces), with
/// `rest` the instance's position in the scene (untracked).
std::vector<PathPlace> pathPlacesOf(const ArcLength& arc, const Timeline& timeline, const MotionPath& path, Vec2 rest);

/// Applies one value to a target of the scene; false if the target does not exist there.
bool applyTrackValue(Scene& scene, const TrackTarget& target, double value);

/// A model's channel coordinates (one per entry of `channels`) for an instance seen at
/// `angles`: yaw and pitch channels from the view, custom channels from the instance's values
/// ("channel:<id>"), else the channel's default, clamped to the channel's range.
std::vector<double> instanceCoords(const std::vector<Channel>& channels, const Instance& instance,
                                   const ViewAngles& angles);
/// The same into `coords`, reusing its memory (frame evaluation).
void instanceCoordsInto(const std::vector<Channel>& channels, const Instance& instance, const ViewAngles& angles,
                        std::vector<double>& coords);

}  // namespace ink
