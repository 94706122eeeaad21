#include <cstdio>
#include "hillshadow/version.hpp"
int main() { std::printf("%s %s\n", hillshadow::kProgramName, hillshadow::kVersion); }
