#pragma once
// what a shard holds, as one list walked by the writer, the reader and the
// reader's checks, so that they cannot disagree (private to dataset/). The
// order is the file's order: it decides the bytes of a shard.
#include <cstddef>
#include <initializer_list>

#include "tcva/dataset/episode.h"
#include "tcva/dataset/shard.h"

namespace tcva::dataset {

// root attributes besides format_version (first) and episodes/samples (written
// by finish()); v(name, field, shape) with the shape of a matrix attribute
template <class Attributes, class V>
void visit_attributes(Attributes& a, V&& v) {
  v("world_id", a.world_id, {});
  v("world_seed", a.world_seed, {});
  v("shard_index", a.shard_index, {});
  v("shard_count", a.shard_count, {});
  v("control_rate", a.control_rate, {});
  v("physics_rate", a.physics_rate, {});
  v("camera_K", a.camera_K, {3, 3});
  v("camera_T_robot_camera", a.camera_T_robot_camera, {4, 4});
  v("image_height", a.image_height, {});
  v("image_width", a.image_width, {});
  v("class_names", a.class_names, {});
  v("action_names", a.action_names, {});
  v("action_low", a.action_low, {});
  v("action_high", a.action_high, {});
  v("turbulence_bins", a.turbulence_bins, {});
  v("config_hash", a.config_hash, {});
  v("tcva_version", a.tcva_version, {});
  v("git_commit", a.git_commit, {});
}

// an episode group's per-step arrays after "image" (chunked and compressed,
// optional on reading, so handled apart); v(name, array, values per step)
template <class E, class V>
void visit_arrays(E& e, V&& v) {
  v("action", e.action, kActionDims);
  v("pose", e.pose, kPoseDims);
  v("pose_after", e.pose_after, kPoseDims);
  v("speed", e.speed, 1);
  v("terrain", e.terrain, 1);
  v("terrain_now", e.terrain_now, 1);
  v("scenery_class", e.scenery_class, 1);
  v("turbulence", e.turbulence, 1);
  v("turbulence_class", e.turbulence_class, 1);
  v("collision", e.collision, 1);
  v("stuck", e.stuck, 1);
  v("slip", e.slip, 1);
  v("slip_fraction", e.slip_fraction, 1);
  v("out_of_bounds", e.out_of_bounds, 1);
  v("flipped", e.flipped, 1);
  v("done", e.done, 1);
}

// per-step arrays added after format 1's first shards: written where an
// episode has them (collect always fills them), read where a shard has them
// (left empty where it does not); v(name, array, values per step)
template <class E, class V>
void visit_optional_arrays(E& e, V&& v) {
  v("traction_deficit", e.traction_deficit, 1);
}

}  // namespace tcva::dataset
