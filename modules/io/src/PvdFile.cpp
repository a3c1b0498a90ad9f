#include "flowlens/io/PvdFile.h"

#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"

namespace flowlens::io {

void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries) {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const auto& e : entries) {
    xml << "    <DataSet timestep=\"" << std::setprecision(10) << e.time
        << "\" group=\"\" part=\"0\" file=\"" << e.relativeFile << "\"/>\n";
  }
  xml << "  </Collection>\n</VTKFile>\n";
  writeTextFileAtomically(file, xml.str());
}

std::vector<PvdEntry> readPvd(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot read .pvd file " + file.string());
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::regex dataset(R"re(<DataSet[^>]*timestep="([^"]*)"[^>]*file="([^"]*)")re");
  std::vector<PvdEntry> entries;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset);
       it != std::sregex_iterator(); ++it) {
    entries.push_back({std::stod((*it)[1].str()), (*it)[2].str()});
  }
  return entries;
}

}  // namespace flowlens::io
