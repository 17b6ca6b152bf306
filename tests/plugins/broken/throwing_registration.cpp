// A library whose register function throws a non-standard exception.
#include <swell/swell.hpp>

SWELL_PLUGIN("throwing_registration", "1.0") {
    throw 42;
}
