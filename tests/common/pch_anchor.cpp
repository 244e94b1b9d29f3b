// The translation unit that carries the tests' precompiled header (tests/CMakeLists.txt,
// conga_test_pch); it has no code of its own.
