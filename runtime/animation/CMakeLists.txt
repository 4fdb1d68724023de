# facet::animation: sampling clips, poses, the player, skinning's joint
# matrices, clips from code. The clips themselves are scene data
# (runtime/scene/animation_clip.h).
facet_runtime_library(animation
  SOURCES animation_player.cpp clip_builder.cpp pose.cpp sampling.cpp skinning.cpp
  USES facet_scene facet_backend_api facet_math facet_core)
facet_unity_build(facet_animation)
