#include "output/vtk_writer.hpp"

#include <cstdio>
#include <cstring>
#include <sstream>

#include "output/atomic_file.hpp"

namespace swell {

namespace {

std::string frame_name(std::size_t index) {
    char name[64];
    std::snprintf(name, sizeof name, "frames/frame_%06zu.vtu", index);
    return name;
}

class AppendedArrays {
  public:
    template <class T>
    std::string add(const std::string& name, const char* vtk_type, int components,
                    const std::vector<T>& values) {
        std::ostringstream header;
        header << "<DataArray type=\"" << vtk_type << "\" Name=\"" << name
               << "\" NumberOfComponents=\"" << components << "\" format=\"appended\" offset=\""
               << data_.size() << "\"/>\n";
        const std::uint64_t bytes = values.size() * sizeof(T);
        data_.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
        data_.append(reinterpret_cast<const char*>(values.data()), bytes);
        return header.str();
    }
    const std::string& data() const { return data_; }

  private:
    std::string data_;
};

}  // namespace

void VtkSeries::write_frame(const ParticleStore& particles, double time) {
    const std::size_t n = particles.size();
    const int dim = particles.dimension();
    AppendedArrays arrays;

    auto vector3 = [&](const std::string& name) {
        std::vector<double> v(3 * n, 0.0);
        ConstVectorColumns c = particles.vector(name);
        for (std::size_t i = 0; i < n; ++i)
            for (int d = 0; d < dim; ++d)
                v[3 * i + d] = c.c[d][i];
        return v;
    };

    std::string points = arrays.add("position", "Float64", 3, vector3("position"));
    std::string point_data;
    for (const auto& name : particles.field_names()) {
        if (name == "position")
            continue;
        if (particles.is_vector(name)) {
            point_data += arrays.add(name, "Float64", 3, vector3(name));
        } else {
            const double* s = particles.scalar(name);
            point_data += arrays.add(name, "Float64", 1, std::vector<double>(s, s + n));
        }
    }
    std::vector<std::uint8_t> kinds(n);
    for (std::size_t i = 0; i < n; ++i)
        kinds[i] = static_cast<std::uint8_t>(particles.kind()[i]);
    point_data += arrays.add("kind", "UInt8", 1, kinds);
    point_data += arrays.add("id", "UInt64", 1,
                             std::vector<std::uint64_t>(particles.id(), particles.id() + n));

    std::vector<std::int64_t> connectivity(n), offsets(n);
    for (std::size_t i = 0; i < n; ++i) {
        connectivity[i] = static_cast<std::int64_t>(i);
        offsets[i] = static_cast<std::int64_t>(i + 1);
    }
    std::string cells = arrays.add("connectivity", "Int64", 1, connectivity);
    cells += arrays.add("offsets", "Int64", 1, offsets);
    cells += arrays.add("types", "UInt8", 1, std::vector<std::uint8_t>(n, 1));  // VTK_VERTEX

    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n"
        << "<!-- kind: 0 fluid, 1 wall, 2 rigid, 3 ghost -->\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n<UnstructuredGrid>\n"
        << "<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
           "format=\"ascii\">"
        << time << "</DataArray></FieldData>\n"
        << "<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
        << "<Points>\n"
        << points << "</Points>\n"
        << "<PointData>\n"
        << point_data << "</PointData>\n"
        << "<Cells>\n"
        << cells << "</Cells>\n"
        << "</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
    std::string contents = xml.str();
    contents += arrays.data();
    contents += "\n</AppendedData>\n</VTKFile>\n";

    std::filesystem::create_directories(folder_ / "frames");
    const std::string name = frame_name(entries_.size());
    write_file_atomically(folder_ / name, contents);
    entries_.emplace_back(time, name);
    write_collection();
}

void VtkSeries::resume(std::vector<Entry> entries) {
    entries_ = std::move(entries);
    if (entries_.empty())
        return;  // the scene writes no frames
    write_collection();
    remove_frames(folder_, entries_.size());
}

void VtkSeries::remove_frames(const std::filesystem::path& folder, std::size_t from) {
    // Frames are numbered from 0 without gaps, so the stale ones follow the last kept.
    for (std::size_t k = from;; ++k) {
        std::error_code ec;
        if (!std::filesystem::remove(folder / frame_name(k), ec))
            break;
    }
    if (from == 0) {
        std::error_code ec;
        std::filesystem::remove(folder / "particles.pvd", ec);
    }
}

void VtkSeries::write_collection() const {
    std::ostringstream pvd;
    pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
    for (const auto& [t, file] : entries_)
        pvd << "  <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << file << "\"/>\n";
    pvd << "</Collection>\n</VTKFile>\n";
    write_file_atomically(folder_ / "particles.pvd", pvd.str());
}

}  // namespace swell
