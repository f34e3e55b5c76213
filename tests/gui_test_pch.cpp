// The translation unit that builds the GUI tests' shared precompiled header (tests/CMakeLists.txt).
