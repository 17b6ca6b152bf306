// What a plugin that acts on the particles sees during a run.
#pragma once

#include <cstdint>

#include "swell/domain.hpp"
#include "swell/particle_store.hpp"

namespace swell {

struct StepContext {
    ParticleStore& particles;
    const Domain& domain;
    double time = 0;        // simulated time at the start of the step [s]
    double dt = 0;          // time step [s]
    std::int64_t step = 0;  // steps completed so far
    double smoothing_length = 0;
    double spacing = 0;
    double rest_density = 0;
};

}  // namespace swell
