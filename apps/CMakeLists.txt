add_subdirectory(common)
add_subdirectory(vmrd)
add_subdirectory(vmrn)
