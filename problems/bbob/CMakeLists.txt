# COCO's BBOB suite: its 24 functions and their instances (gfobench::problems) and its page of
# the report, COCO's view of a suite (gfobench::report). Added once both targets exist.
target_sources(gfo_problems PRIVATE
  bbob.cpp
  ill_conditioned.cpp
  instance_generator.cpp
  moderate.cpp
  multimodal.cpp
  separable.cpp
  transformations.cpp
  vector_math.cpp
  weak_structure.cpp
)
target_sources(gfo_report PRIVATE report_section.cpp)
# Eigen builds the BBOB rotations; it stays out of the public headers.
target_link_libraries(gfo_problems PRIVATE Eigen3::Eigen)
# The BBOB arithmetic is COCO's operation for operation, unfused (-ffp-contract=off, as on every
# target of ours: f19 and f23 amplify the last bit of a rotated coordinate into 1e-10 of the
# value). glibc's vector math library (libmvec) evaluates the BBOB transformations two values at
# a time; without it the same code calls <cmath> one value at a time.
find_library(GFO_LIBMVEC NAMES mvec)
if(GFO_LIBMVEC)
  target_link_libraries(gfo_problems PRIVATE ${GFO_LIBMVEC})
  target_compile_definitions(gfo_problems PRIVATE GFO_HAVE_LIBMVEC)
endif()
