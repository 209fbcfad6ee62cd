// Version string of the conmin module (the project version, set by CMake).
namespace conmin {
const char* version() { return "0.1.0"; }
}  // namespace conmin
