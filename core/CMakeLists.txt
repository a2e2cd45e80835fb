# Pure math and data: C++20, Eigen, nlohmann-json. No Qt, MuJoCo, OpenCV or sockets (docs/ARCHITECTURE.md).
file(GLOB INFOSEARCH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
infosearch_library(core
  SOURCES ${INFOSEARCH_CORE_SOURCES}
  PUBLIC_LIBS Eigen3::Eigen nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(infosearch_core PUBLIC Threads::Threads)
# nlohmann/json is parsed by most sources through the public headers: once, precompiled (docs/ARCHITECTURE.md "Build
# helpers").
target_precompile_headers(infosearch_core PRIVATE <nlohmann/json.hpp>)
