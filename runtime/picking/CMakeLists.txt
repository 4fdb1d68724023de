# facet::picking: what a pixel shows, by ray (pick_ray.h, pick_scene.h): rays from
# a camera, ray-box and ray-triangle tests, a bounding-volume hierarchy per
# primitive. Above the render front end in the layer order, beside it in what it
# uses: the scene, the animation's joint matrices, the math.
facet_runtime_library(picking SOURCES intersect.cpp pick_ray.cpp pick_scene.cpp triangle_bvh.cpp
  USES facet_animation facet_scene facet_backend_api facet_math facet_core)
facet_unity_build(facet_picking)
