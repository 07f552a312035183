#include "qtutor/render/sheet/sheet_sink.hpp"

#include <sstream>
#include <stdexcept>

namespace qtutor {

namespace fs = std::filesystem;

namespace {

// Collects the bytes and writes them to the sink when closed.
class MemoryStream final : public StreamedFile {
public:
    MemoryStream(MemorySheetSink& sink, fs::path file) : m_sink(sink), m_file(std::move(file)) {}
    std::ostream& stream() override { return m_stream; }
    void close() override { m_sink.write(m_file, m_stream.view()); }

private:
    MemorySheetSink& m_sink;
    fs::path m_file;
    std::ostringstream m_stream;
};

} // namespace

void MemorySheetSink::reserve(const std::vector<fs::path>& files) {
    for (const auto& file : files) m_reserved.push_back(file.generic_string());
}

void MemorySheetSink::write(const fs::path& file, std::string_view bytes) {
    const auto [it, inserted] = m_files.emplace(file.generic_string(), bytes);
    if (!inserted) throw std::logic_error(file.generic_string() + " was written twice");
}

std::unique_ptr<StreamedFile> MemorySheetSink::open(const fs::path& file) {
    return std::make_unique<MemoryStream>(*this, file);
}

} // namespace qtutor
