#include "recorders/output_file.hpp"

#include "core/file_io.hpp"

namespace skyherd {

// core/file_io's checked write: one implementation for every command.
void write_output_file(const std::string& path, const std::string& text) { write_file(path, text); }

}  // namespace skyherd
