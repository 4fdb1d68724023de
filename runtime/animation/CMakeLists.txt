# Sources of runtime/animation (clips, sampling, poses, the player, skinning's
# joint matrices). clip.h is header-only.
target_sources(facet_runtime PRIVATE animation_player.cpp clip_builder.cpp pose.cpp sampling.cpp skinning.cpp)
