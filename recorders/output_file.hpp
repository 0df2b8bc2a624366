#pragma once
// Writing a whole output file with every write and the close checked: a
// full disk or a vanished directory is an error naming the file, never a
// short file that looks complete.
#include <string>

namespace skyherd {

// Throws WriteError ("cannot write PATH: reason", exit status 5): core/file_io.hpp.
void write_output_file(const std::string& path, const std::string& text);

}  // namespace skyherd
