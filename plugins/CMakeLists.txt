# One folder per plugin library; each registers its types from one entry point.
add_subdirectory(kernels)
add_subdirectory(eos)
add_subdirectory(boundaries)
add_subdirectory(rigid)
add_subdirectory(controllers)
