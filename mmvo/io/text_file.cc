#include "mmvo/io/text_file.h"

#include <fstream>
#include <stdexcept>

namespace mmvo {

void WriteTextFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace mmvo
