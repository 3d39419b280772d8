# CPU implementations of the HyperFun library, relative to hf2glsl/. One file per section of
# LIBRARY.md; builtins.cpp joins their tables (library/groups.hpp).
set(HF2GLSL_LIBRARY_SOURCES
    library/math.cpp
    library/primitives.cpp
    library/convolution.cpp
    library/transformations.cpp
    library/blends.cpp
    library/distance.cpp
    library/sardef.cpp
    library/sardef_interval.cpp
    library/attributes.cpp
    library/perlin.cpp)
