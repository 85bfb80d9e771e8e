# The floating-point reference VIO: one folder per module, each on the ones
# before it (common at the base, vio on all).
foreach(module common vfe ife be vio)
  add_subdirectory(${module})
endforeach()
