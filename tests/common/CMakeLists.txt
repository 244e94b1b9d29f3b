# The tests of the common layer (include/conga/common/, every module may include it), one file
# per header, in one program. (This folder also holds the helpers other tests include.)
conga_add_test_group(common_tests TESTS sincos symmetric_eigen)
