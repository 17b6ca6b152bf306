#include "simulation/checkpoint_file.hpp"

#include <cstring>

#include "errors.hpp"
#include "json/input_json.hpp"
#include "output/atomic_file.hpp"

namespace swell {

namespace {
constexpr char magic[8] = {'S', 'W', 'E', 'L', 'L', 'C', 'K', 'P'};
constexpr std::size_t fixed_head = 8 + 4 + 8;

std::uint64_t fnv1a(const char* data, std::size_t n) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::size_t i = 0; i < n; ++i) {
        h ^= static_cast<unsigned char>(data[i]);
        h *= 0x100000001b3ULL;
    }
    return h;
}

template <class T>
void append(std::string& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

template <class T>
T read_at(const std::string& in, std::size_t at) {
    T value;
    std::memcpy(&value, in.data() + at, sizeof(T));
    return value;
}
}  // namespace

const std::string& CheckpointContents::blob(const std::string& name) const {
    for (const auto& [n, bytes] : blobs)
        if (n == name)
            return bytes;
    throw InputError("the checkpoint has no data block '" + name + "'");
}

void write_checkpoint_file(const std::filesystem::path& file, const CheckpointContents& contents) {
    nlohmann::json header = contents.header;
    header["blobs"] = nlohmann::json::array();
    for (const auto& [name, bytes] : contents.blobs)
        header["blobs"].push_back({{"name", name}, {"bytes", bytes.size()}});
    const std::string text = header.dump();
    std::string out(magic, sizeof magic);
    append<std::uint32_t>(out, checkpoint_format_version);
    append<std::uint64_t>(out, text.size());
    out += text;
    for (const auto& [name, bytes] : contents.blobs)
        out += bytes;
    append<std::uint64_t>(out, fnv1a(out.data(), out.size()));
    write_file_atomically(file, out, Sync::to_disk);  // a resume point
}

CheckpointContents parse_checkpoint(const std::string& in, const std::string& name) {
    auto refuse = [&](const std::string& why) -> InputError {
        return InputError("checkpoint " + name + ": " + why);
    };
    if (in.size() < sizeof magic || std::memcmp(in.data(), magic, sizeof magic) != 0)
        throw refuse("not a swell checkpoint (expected the bytes SWELLCKP at the start)");
    if (in.size() < fixed_head + 8)
        throw refuse("truncated: " + std::to_string(in.size()) +
                     " bytes, shorter than the fixed header");
    const auto version = read_at<std::uint32_t>(in, 8);
    if (version != checkpoint_format_version)
        throw refuse("format version " + std::to_string(version) + ", this swell reads version " +
                     std::to_string(checkpoint_format_version));
    const auto header_size = read_at<std::uint64_t>(in, 12);
    if (header_size > in.size() - fixed_head - 8)
        throw refuse("truncated: the header says " + std::to_string(header_size) +
                     " bytes of header, the file has " + std::to_string(in.size()) + " in all");
    // The checksum comes before parsing anything else, so that a damaged file
    // is named as damaged rather than as whatever it happens to look like.
    const std::size_t body = in.size() - 8;
    const auto stored = read_at<std::uint64_t>(in, body);
    CheckpointContents contents;
    if (const auto fault = read_input_json(in.substr(fixed_head, header_size), contents.header)) {
        if (stored != fnv1a(in.data(), body))
            throw refuse("truncated or corrupt (the checksum does not match)");
        throw refuse(fault->kind == JsonFault::Kind::syntax
                         ? std::string("corrupt header (not JSON)")
                         : "corrupt header (" + fault->describe() + ")");
    }
    std::size_t at = fixed_head + header_size;
    std::size_t expected = 0;
    try {
        for (const auto& b : contents.header.at("blobs"))
            expected += b.at("bytes").get<std::size_t>();
    } catch (const std::exception&) {
        throw refuse("corrupt header (no list of data blocks)");
    }
    if (at + expected != body)
        throw refuse("truncated or padded: the header lists " + std::to_string(expected) +
                     " bytes of data, the file holds " + std::to_string(body - at));
    if (stored != fnv1a(in.data(), body))
        throw refuse("corrupt (the checksum does not match)");
    for (const auto& b : contents.header["blobs"]) {
        const std::size_t n = b["bytes"].get<std::size_t>();
        contents.blobs.emplace_back(b["name"].get<std::string>(), in.substr(at, n));
        at += n;
    }
    return contents;
}

CheckpointContents read_checkpoint_file(const std::filesystem::path& file) {
    const std::optional<std::string> bytes = read_whole_file(file);
    if (!bytes)
        throw InputError("checkpoint " + file.string() + ": cannot be opened");
    return parse_checkpoint(*bytes, file.string());
}

}  // namespace swell
