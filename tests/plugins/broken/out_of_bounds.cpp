// A boundary condition with an off-by-one loop: it writes one double past the
// end of the density column after the first step's integration. The column
// may hold more than it uses (a sort swaps in a reused buffer), so the write
// can land inside the vector's memory: the sanitizer build annotates vectors
// (_GLIBCXX_SANITIZE_VECTOR) and reports that as a container-overflow, or as
// a heap-buffer-overflow past the allocation. No check of the core can see
// this; the sanitizer build must, and its report must point into this library.
#include <swell/swell.hpp>

struct WritesPastTheEnd : swell::BoundaryCondition {
    static constexpr const char* type_name = "writes_past_end";
    static constexpr const char* summary = "writes density[size()] (one past the end)";
    static std::vector<swell::ParameterSpec> parameters() { return {}; }
    WritesPastTheEnd(const swell::Parameters&, const swell::PluginContext&) {}
    void after_integration(swell::StepContext& context) override {
        double* density = context.particles.scalar(swell::field::density);
        const std::size_t n = context.particles.size();
        for (std::size_t i = 0; i <= n; ++i)  // the bug: <= instead of <
            density[i] = context.rest_density;
    }
};

SWELL_PLUGIN("out_of_bounds", "1.0") {
    registrar.add<WritesPastTheEnd>();
}
