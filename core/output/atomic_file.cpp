#include "output/atomic_file.hpp"

#include <fstream>

#include "errors.hpp"

namespace swell {

void write_file_atomically(const std::filesystem::path& file, const std::string& contents) {
    std::filesystem::path temporary = file;
    temporary += ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out)
            throw RunError("cannot write " + temporary.string());
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.flush();
        if (!out)
            throw RunError("writing " + temporary.string() + " failed (disk full?)");
    }
    std::error_code ec;
    std::filesystem::rename(temporary, file, ec);
    if (ec)
        throw RunError("cannot rename " + temporary.string() + " to " + file.string() + ": " +
                       ec.message());
}

}  // namespace swell
