// Version string of the fem module (the project version, set by CMake).
namespace fem {
const char* version() { return "0.1.0"; }
}  // namespace fem
