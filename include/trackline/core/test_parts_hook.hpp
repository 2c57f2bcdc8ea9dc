#pragma once
/// @file
/// The one place where a test build (tests/parts) appends its test-only parts to the three
/// registries (plant/vessel_type.hpp, guidance/path_params.hpp, control/controller.hpp): when
/// TRACKLINE_TEST_PARTS names a header, it is included here and defines TRACKLINE_TEST_VESSELS,
/// TRACKLINE_TEST_PATHS and TRACKLINE_TEST_CONTROLLERS as ", TestPart", which each registry
/// line appends; otherwise the three are empty. Each registry includes this after the headers
/// of its own parts, so that the test parts may use the concepts' headers (not the registries).

#ifdef TRACKLINE_TEST_PARTS
#include TRACKLINE_TEST_PARTS
#endif

#ifndef TRACKLINE_TEST_VESSELS
#define TRACKLINE_TEST_VESSELS
#endif
#ifndef TRACKLINE_TEST_PATHS
#define TRACKLINE_TEST_PATHS
#endif
#ifndef TRACKLINE_TEST_CONTROLLERS
#define TRACKLINE_TEST_CONTROLLERS
#endif
