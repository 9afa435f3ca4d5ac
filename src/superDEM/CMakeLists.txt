cmake_minimum_required(VERSION 3.16)
project(superDEM VERSION 0.1.0 LANGUAGES CXX)

option(SUPERDEM_BUILD_TESTS "Build the superDEM GoogleTest suite" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Implementation files may use C++17; the public headers are kept C++11-clean
# (checked by the superDEM_header_check target below).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
    find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3 REQUIRED)
    add_library(Eigen3::Eigen INTERFACE IMPORTED)
    set_target_properties(Eigen3::Eigen PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${EIGEN3_INCLUDE_DIR}")
endif()

include(GNUInstallDirs)

set(SUPERDEM_SOURCES
    src/Superquadric.C
    src/Material.C
    src/ParticleSystem.C
    src/Integrator.C
    src/NeighbourSearch.C
    src/BroadPhase.C
    src/NarrowPhase.C
    src/CylinderContact.C
    src/CylinderPlaneContact.C
    src/ContactLaw.C
    src/Lubrication.C
    src/DragLaws.C
    src/DemSolver.C
    src/DemSolverEvaluation.C
    src/DemSolverHistory.C
    src/DemSolverSetup.C
    src/DemSolverTimeStep.C
    src/Insertion.C
    src/VtkWriter.C
)

add_library(superDEM SHARED ${SUPERDEM_SOURCES})
target_include_directories(superDEM PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(superDEM PUBLIC Eigen3::Eigen)
target_compile_options(superDEM PRIVATE -Wall -Wextra)
# Calls inside the library need not go through the PLT (nobody interposes
# its functions): GCC may then inline them, e.g. DemSolver::totalForce in
# the integration loop. The code generated for each function is unchanged.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(superDEM PRIVATE -fno-semantic-interposition)
endif()
# Nothing here reads errno: without it, every std::sqrt is the bare
# instruction instead of the instruction, a test and a call kept for
# negative arguments. The results are the same (IEEE sqrt either way).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(superDEM PRIVATE -fno-math-errno)
endif()

# Optional OpenMP for the contact detection and the integration loops
# (DemSolver::setThreads, OMP_NUM_THREADS); results do not depend on the
# thread count. -DSUPERDEM_OPENMP=OFF builds a serial library.
option(SUPERDEM_OPENMP "Use OpenMP threads in DemSolver if available" ON)
if(SUPERDEM_OPENMP)
    find_package(OpenMP)
    if(OpenMP_CXX_FOUND)
        target_link_libraries(superDEM PRIVATE OpenMP::OpenMP_CXX)
    endif()
endif()
set_target_properties(superDEM PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

install(TARGETS superDEM
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(SUPERDEM_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)

    # Every public header must compile on its own under -std=c++11 (it is
    # included by an OpenFOAM v1912 solver). One generated translation unit
    # per header, compiled as C++11 without extensions.
    file(GLOB SUPERDEM_PUBLIC_HEADERS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/include
         ${CMAKE_CURRENT_SOURCE_DIR}/include/superDEM/*.H
         ${CMAKE_CURRENT_SOURCE_DIR}/include/superDEM/ibm/*.H)
    set(HEADER_CHECK_SOURCES)
    foreach(hdr ${SUPERDEM_PUBLIC_HEADERS})
        get_filename_component(hname ${hdr} NAME_WE)
        set(gen ${CMAKE_CURRENT_BINARY_DIR}/headerCheck/check_${hname}.C)
        file(WRITE ${gen}.in "#include \"${hdr}\"\n#include \"${hdr}\"\n")
        configure_file(${gen}.in ${gen} COPYONLY)
        list(APPEND HEADER_CHECK_SOURCES ${gen})
    endforeach()
    add_library(superDEM_header_check OBJECT ${HEADER_CHECK_SOURCES})
    target_link_libraries(superDEM_header_check PRIVATE Eigen3::Eigen)
    target_include_directories(superDEM_header_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    set_target_properties(superDEM_header_check PROPERTIES
        CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    target_compile_options(superDEM_header_check PRIVATE -Wall -Wextra -pedantic)
    add_test(NAME headers_compile_cxx11
        COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target superDEM_header_check)

    set(SUPERDEM_TESTS
        testSuperquadric
        testParticleSystem
        testIntegrator
        testNeighbourSearch
        testNarrowPhase
        testCylinderContact
        testContactLaw
        testResting
        testStress
        testVolumeFraction
        testInsertion
        testThreads
        testLubrication
        testDragLaws
    )
    foreach(t ${SUPERDEM_TESTS})
        add_executable(${t} tests/${t}.C)
        target_link_libraries(${t} PRIVATE superDEM GTest::gtest GTest::gtest_main)
        target_compile_options(${t} PRIVATE -Wall -Wextra)
        gtest_discover_tests(${t} DISCOVERY_TIMEOUT 30)
    endforeach()
endif()
