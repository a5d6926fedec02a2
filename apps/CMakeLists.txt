add_subdirectory(vmrd)
if(VMRD_WITH_TORCH)
  add_subdirectory(vmrn)
endif()
