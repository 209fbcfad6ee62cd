// Version string of the bem module (the project version, set by CMake).
namespace bem {
const char* version() { return "0.1.0"; }
}  // namespace bem
