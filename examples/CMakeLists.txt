# Example programs; each folder below holds one short program a user can copy.
foreach(dir experiments demo algebra)
  add_subdirectory(${dir})
endforeach()
