/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "particleEntries.H"
#include "particleInput.H"
#include "eigenConversion.H"
#include "unitConversion.H"
#include "IOdictionary.H"
#include "fileOperation.H"

#include <stdexcept>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{

//- Stop unless every half-length of h lies in [minSize, maxSize]
void checkSize(const dictionary& dict, const word& key, const vector& h)
{
    const scalar lo = particleInput::minSize;
    const scalar hi = particleInput::maxSize;
    if (!(cmptMin(h) >= lo && cmptMax(h) <= hi))
    {
        FatalIOErrorInFunction(dict)
            << key << " of " << dict.name() << " gives half-lengths " << h
            << " m outside [" << lo << ", " << hi << "] m"
            << exit(FatalIOError);
    }
}

} // End anonymous namespace
} // End namespace Foam


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

namespace Foam
{
namespace particleEntries
{

superDEM::MotionMode readMotion(const dictionary& dict)
{
    const word motion(dict.get<word>("motion"));
    if (motion == "fixed") return superDEM::MotionMode::Fixed;
    if (motion == "prescribed") return superDEM::MotionMode::Prescribed;
    if (motion == "free") return superDEM::MotionMode::Free;

    FatalIOErrorInFunction(dict)
        << "motion '" << motion << "' in " << dict.name()
        << ": expected fixed, prescribed or free"
        << exit(FatalIOError);
    return superDEM::MotionMode::Fixed;
}


Eigen::Quaterniond readOrientation
(
    const dictionary& dict,
    const bool allowRandom,
    bool& isRandom
)
{
    isRandom = false;
    if (dict.found("quaternion") && dict.found("orientation"))
    {
        FatalIOErrorInFunction(dict)
            << "quaternion and orientation in " << dict.name()
            << ": give one of them" << exit(FatalIOError);
    }
    if (dict.found("quaternion"))
    {
        const List<scalar> q(dict.get<List<scalar>>("quaternion"));
        if (q.size() != 4 || mag(q[0]) + mag(q[1]) + mag(q[2]) + mag(q[3]) < VSMALL)
        {
            FatalIOErrorInFunction(dict)
                << "quaternion in " << dict.name()
                << " needs four numbers (w x y z), not all zero"
                << exit(FatalIOError);
        }
        return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
    }
    if (dict.found("orientation") && !dict.isDict("orientation"))
    {
        const word w(dict.get<word>("orientation"));
        if (!allowRandom || w != "random")
        {
            FatalIOErrorInFunction(dict)
                << "orientation '" << w << "' in " << dict.name() << ": expected "
                << (allowRandom ? "random or " : "") << "{ axis (x y z); angle deg; }"
                << exit(FatalIOError);
        }
        isRandom = true;
        return Eigen::Quaterniond::Identity();
    }
    if (dict.found("orientation"))
    {
        const dictionary& o = dict.subDict("orientation");
        particleInput::checkKeywords(o, {"axis", "angle"});
        const vector axis(o.get<vector>("axis"));
        if (mag(axis) < VSMALL)
        {
            FatalIOErrorInFunction(o)
                << "orientation axis in " << dict.name() << " is zero"
                << exit(FatalIOError);
        }
        const scalar angle = degToRad(o.get<scalar>("angle"));
        return Eigen::Quaterniond(Eigen::AngleAxisd(angle, toEigen(axis/mag(axis))));
    }
    return Eigen::Quaterniond::Identity();
}


superDEM::Superquadric readShape(const dictionary& dict)
{
    const word shape(dict.get<word>("shape"));
    try
    {
        if (shape == "sphere")
        {
            const scalar d = dict.get<scalar>("diameter");
            if (!(d > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "diameter " << d << " in " << dict.name()
                    << " must be positive" << exit(FatalIOError);
            }
            checkSize(dict, "diameter", vector::one*0.5*d);
            return superDEM::Superquadric::sphere(0.5*d);
        }
        if (shape == "superquadric")
        {
            const vector h(dict.get<vector>("halfLengths"));
            if (cmptMin(h) > 0)
            {
                checkSize(dict, "halfLengths", h);
            }
            return superDEM::Superquadric
            (
                h.x(), h.y(), h.z(),
                dict.get<scalar>("epsilon1"),
                dict.get<scalar>("epsilon2")
            );
        }
    }
    catch (const std::invalid_argument& err)
    {
        FatalIOErrorInFunction(dict)
            << "shape of " << dict.name() << ": " << err.what()
            << exit(FatalIOError);
    }

    FatalIOErrorInFunction(dict)
        << "shape '" << shape << "' in " << dict.name()
        << ": expected sphere or superquadric"
        << exit(FatalIOError);
    return superDEM::Superquadric::sphere(1);
}


scalar readDensity(const dictionary& p)
{
    if (!p.found("density"))
    {
        return 0;
    }
    const scalar rho = p.get<scalar>("density");
    if (!(rho > 0))
    {
        FatalIOErrorInFunction(p)
            << "density of " << p.name() << " must be positive"
            << exit(FatalIOError);
    }
    return rho;
}


void checkVector(const dictionary& d, const word& key, const vector& v)
{
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z()))
    {
        FatalIOErrorInFunction(d)
            << key << " " << v << " in " << d.name() << " is not finite"
            << exit(FatalIOError);
    }
}


const dictionary& sectionEntry
(
    const dictionary& sectionDict,
    const word& section,
    const entry& e
)
{
    if (!e.isDict())
    {
        FatalIOErrorInFunction(sectionDict)
            << section << ": '" << e.keyword() << "' is not a dictionary"
            << exit(FatalIOError);
    }
    return e.dict();
}


fileName checkedDictionaryFile(const IOobject& io)
{
    const fileName file(typeFilePath<IOdictionary>(io));
    if (file.empty())
    {
        return file;
    }

    // (a copy that does not read: readHeader then reports instead of
    // failing on its own with a message about the stream)
    IOobject header(io);
    header.readOpt() = IOobject::NO_READ;
    autoPtr<ISstream> isPtr(fileHandler().NewIFstream(file));
    ISstream& is = isPtr();
    if (!is.good() || !header.readHeader(is))
    {
        FatalIOErrorInFunction(is)
            << file << " exists but is empty or does not start with the header"
            << nl << "    FoamFile { version 2.0; format ascii; class "
            << IOdictionary::typeName << "; object " << io.name() << "; }"
            << exit(FatalIOError);
    }
    if (header.headerClassName() != IOdictionary::typeName)
    {
        FatalIOErrorInFunction(is)
            << "class '" << header.headerClassName() << "' in the FoamFile header of "
            << file << ": expected " << IOdictionary::typeName
            << exit(FatalIOError);
    }
    return file;
}

} // End namespace particleEntries
} // End namespace Foam


// ************************************************************************* //
