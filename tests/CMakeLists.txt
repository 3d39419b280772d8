find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(frontend)
add_subdirectory(library)
add_subdirectory(spec)
add_subdirectory(gpu)
add_subdirectory(render)
