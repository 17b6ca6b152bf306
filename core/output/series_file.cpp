#include "output/series_file.hpp"

#include "errors.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {

// The file's first `n` bytes (fewer when it is shorter).
std::string head_of(const fs::path& file, std::size_t n) {
    std::ifstream in(file, std::ios::binary);
    std::string bytes(n, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(n));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    return bytes;
}

// The byte at `at`, or -1 past the end.
int byte_at(const fs::path& file, std::uint64_t at) {
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(at));
    const int c = in.get();
    return in ? c : -1;
}

}  // namespace

SeriesFile::SeriesFile(const fs::path& file, const std::string& header,
                       const std::optional<SeriesLengths>& resume)
    : file_(file) {
    const std::string first_line = header + "\n";
    if (!resume) {
        out_.open(file, std::ios::binary | std::ios::trunc);
        if (!out_)
            throw RunError("cannot write " + file.string());
        write_row(header);
        return;
    }
    const std::string name = file.filename().string();
    const auto it = resume->find(name);
    if (it == resume->end())
        throw InputError("cannot resume " + file.string() +
                         ": the checkpoint records no length for it (expected one for every "
                         "series file of the scene)");
    const std::uint64_t length = it->second;
    std::error_code ec;
    const std::uint64_t size = fs::file_size(file, ec);
    if (ec)
        throw InputError("cannot resume " + file.string() +
                         ": expected the series file of the "
                         "interrupted run, found none (" +
                         ec.message() + ")");
    if (size < length)
        throw InputError("cannot resume " + file.string() + ": expected at least " +
                         std::to_string(length) + " bytes (its length at the checkpoint), found " +
                         std::to_string(size));
    if (head_of(file, first_line.size()) != first_line)
        throw InputError("cannot resume " + file.string() +
                         ": expected it to start with the header '" + header +
                         "', found another first line");
    // The checkpoint was written between two whole rows.
    if (length < first_line.size() || byte_at(file, length - 1) != '\n')
        throw InputError("cannot resume " + file.string() + ": expected a row to end at byte " +
                         std::to_string(length) + " (its length at the checkpoint), found none");
    fs::resize_file(file, length, ec);
    if (ec)
        throw RunError("cannot cut " + file.string() + " back to " + std::to_string(length) +
                       " bytes: " + ec.message());
    out_.open(file, std::ios::binary | std::ios::app);
    if (!out_)
        throw RunError("cannot append to " + file.string());
    bytes_ = length;
}

void SeriesFile::write_row(const std::string& row) {
    std::string line = row;
    line += '\n';
    out_.write(line.data(), static_cast<std::streamsize>(line.size()));
    out_.flush();
    if (!out_)
        throw RunError("writing " + file_.string() + " failed (disk full?)");
    bytes_ += line.size();
}

void SeriesFile::record(SeriesLengths& lengths) const {
    lengths[file_.filename().string()] = bytes_;
}

}  // namespace swell
