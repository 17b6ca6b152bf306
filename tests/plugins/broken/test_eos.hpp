// A minimal equation of state for the broken-plugin tests.
#pragma once

#include <swell/swell.hpp>

struct TestEquationOfState : swell::EquationOfState {
    static std::vector<swell::ParameterSpec> parameters() { return {}; }
    void pressure(const double*, double* p, std::size_t n) const override {
        for (std::size_t i = 0; i < n; ++i)
            p[i] = 0;
    }
    double sound_speed() const override { return 10; }
};
