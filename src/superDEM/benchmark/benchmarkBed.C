/*---------------------------------------------------------------------------*\
Application
    benchmarkBed

Description
    Cost of DemSolver on a settled bed without OpenFOAM: reads a
    <time>/uniform/particleState written by superDEMFoam for the
    tutorials/vollmariPacking cases (positions, velocities, orientations,
    angular velocities and the contact history), rebuilds the bed of the
    tutorial's constant/particleProperties (shape, materials, box walls,
    gravity, deltaT of the settling run) and runs a number of steps on one
    thread. Meant for instruction counts under
        valgrind --tool=callgrind benchmarkBed cylinders <state> 200
    which are repeatable on a loaded machine (wall-clock rates are not).

Usage
    benchmarkBed cylinders|spheres <particleState> [steps]

\*---------------------------------------------------------------------------*/

#include "superDEM/DemSolver.H"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

//- Numbers of the list entry "<keyword> N ( ( a b c ) ... )" of an OpenFOAM
//  dictionary text, searched from position 'from'
std::vector<double> readList
(
    const std::string& text,
    const std::string& keyword,
    std::size_t width,
    std::size_t from = 0
)
{
    const std::size_t at = text.find("\n" + keyword + " ", from);
    if (at == std::string::npos)
    {
        throw std::runtime_error("benchmarkBed: no entry " + keyword);
    }
    const char* c = text.c_str() + at + keyword.size() + 2;
    char* end = nullptr;
    const long n = std::strtol(c, &end, 10);
    std::vector<double> values;
    values.reserve(n*width);
    c = end;
    while (values.size() < n*width)
    {
        while (*c == ' ' || *c == '(' || *c == ')' || *c == '\n') ++c;
        values.push_back(std::strtod(c, &end));
        if (end == c) throw std::runtime_error("benchmarkBed: bad list " + keyword);
        c = end;
    }
    return values;
}

} // anonymous namespace


int main(int argc, char** argv)
{
    if (argc < 3)
    {
        std::cerr << "Usage: benchmarkBed cylinders|spheres <particleState> [steps]\n";
        return 1;
    }
    const std::string bed = argv[1];
    const int steps = argc > 3 ? std::atoi(argv[3]) : 200;
    if (bed != "cylinders" && bed != "spheres")
    {
        std::cerr << "benchmarkBed: bed is cylinders or spheres\n";
        return 1;
    }
    const bool cylinders = bed == "cylinders";

    std::ifstream in(argv[2]);
    if (!in)
    {
        std::cerr << "benchmarkBed: cannot read " << argv[2] << '\n';
        return 1;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();

    // ---- the bed of tutorials/vollmariPacking/<bed>/constant/particleProperties
    superDEM::ParticleSystem ps;
    superDEM::MaterialTable& mt = ps.materials();
    const int particleMaterial = mt.addMaterial
    (
        superDEM::Material(cylinders ? 708.5 : 772.5, 1e7, 0.3)
    );
    const int wallMaterial = mt.addMaterial(superDEM::Material(1190, 1e7, 0.3));
    const double rolling = cylinders ? 0.05 : 0.0;
    mt.setPair(particleMaterial, particleMaterial, 0.5, 0.4, rolling);
    mt.setPair(particleMaterial, wallMaterial, 0.5, 0.3, rolling);
    mt.setPair(wallMaterial, wallMaterial, 0.5, 0.3);
    const double side = cylinders ? 0.055 : 0.11;
    ps.addBoxWalls(Eigen::Vector3d::Zero(), Eigen::Vector3d(side, side, 0.41), wallMaterial);
    const int shape = ps.addShape
    (
        cylinders
      ? superDEM::Superquadric(3.05e-3, 3.05e-3, 3.1e-3, 1e-4, 1)
      : superDEM::Superquadric(3.6e-3, 3.6e-3, 3.6e-3, 1, 1)
    );
    // deltaT auto of the settling runs (log.superDEMFoam)
    const double dt = cylinders ? 6.9439622e-06 : 7.371913e-06;

    const std::vector<double> x = readList(text, "position", 3);
    const std::vector<double> v = readList(text, "velocity", 3);
    const std::vector<double> w = readList(text, "angularVelocity", 3);
    const std::vector<double> q = readList(text, "quaternion", 4);
    const std::size_t n = x.size()/3;
    for (std::size_t i = 0; i < n; ++i)
    {
        ps.addParticle
        (
            shape, particleMaterial,
            Eigen::Vector3d(x[3*i], x[3*i + 1], x[3*i + 2]),
            Eigen::Quaterniond(q[4*i], q[4*i + 1], q[4*i + 2], q[4*i + 3]),
            Eigen::Vector3d(v[3*i], v[3*i + 1], v[3*i + 2]),
            Eigen::Vector3d(w[3*i], w[3*i + 1], w[3*i + 2])
        );
    }

    superDEM::DemSolver dem(ps);
    dem.setGravity(Eigen::Vector3d(0, 0, -9.81));
    dem.setThreads(1);

    // ---- contact history (as particleInput::readState)
    const std::size_t contacts = text.find("\ncontacts");
    if (contacts != std::string::npos)
    {
        const std::vector<double> pairs = readList(text, "    pairs", 3, contacts);
        const std::vector<double> spring = readList(text, "    spring", 3, contacts);
        const std::vector<double> normal = readList(text, "    normal", 3, contacts);
        std::vector<superDEM::ContactHistoryEntry> history(pairs.size()/3);
        for (std::size_t k = 0; k < history.size(); ++k)
        {
            superDEM::ContactHistoryEntry& e = history[k];
            const int flags = static_cast<int>(pairs[3*k + 2]);
            e.first = static_cast<std::size_t>(pairs[3*k]);
            e.second = static_cast<std::size_t>(pairs[3*k + 1]);
            e.wall = (flags & 1) != 0;
            e.touching = (flags & 2) != 0;
            e.spring = Eigen::Vector3d(spring[3*k], spring[3*k + 1], spring[3*k + 2]);
            e.normal = Eigen::Vector3d(normal[3*k], normal[3*k + 1], normal[3*k + 2]);
        }
        dem.restoreContacts(history);
    }

    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) dem.advance(dt, 1);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // A digest of the final state: equal digests, equal results
    double digest = 0.0;
    const superDEM::ParticleState& p = dem.system().particles();
    for (std::size_t i = 0; i < n; ++i)
    {
        digest += p.position[i].sum() + 1e-3*p.orientation[i].coeffs().sum();
    }

    const superDEM::SolverStatistics& st = dem.statistics();
    std::printf
    (
        "benchmarkBed %s: %zu particles, %d steps of %g s, contacts %zu + %zu,"
        " candidate pairs %zu\n    kinetic energy %.15e J, state digest %.15e\n"
        "    %.4g s wall clock: %.4g particle-steps/s\n",
        bed.c_str(), n, steps, dt,
        static_cast<std::size_t>(st.particleContacts),
        static_cast<std::size_t>(st.wallContacts),
        static_cast<std::size_t>(st.candidatePairs),
        dem.system().kineticEnergy(), digest,
        seconds, n*double(steps)/seconds
    );
    return 0;
}
