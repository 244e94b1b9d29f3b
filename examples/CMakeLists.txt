# Example programs; each folder below holds one short program a user can copy.
foreach(dir experiments demo algebra balance_plate)
  add_subdirectory(${dir})
endforeach()
