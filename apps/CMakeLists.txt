add_subdirectory(vmrd)
