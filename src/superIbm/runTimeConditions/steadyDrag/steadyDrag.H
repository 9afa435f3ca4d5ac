/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::functionObjects::runTimeControls::steadyDrag

Description
    A runTimeCondition of OpenFOAM's runTimeControl function object that is
    satisfied once the drag of every fixed or prescribed particle has
    settled: with W = window convective times d/Uref (d the largest
    volume-equivalent diameter), for every particle

    - the range (max - min)/|mean| of C_D over the last W and
    - the change of C_D still to come, relative to |mean|, estimated from
      the means m0, m1, m2 of C_D over the last three windows W (see
      estimate)

    are both below tolerance. The range alone fires too early on a slowly
    decaying mode (SIMPLE at low Re) and at a turning point of C_D.

    The C_D of a step is sampled when the function object executes, at the
    start of the next step; runTimeControl then writes that step and ends
    the run. After a jump of iterationExtrapolation that moved a C_D by
    more than half the tolerance the samples before it are forgotten.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        steadyStop
        {
            type            runTimeControl;
            libs            ("libutilityFunctionObjects.so");
            conditions
            {
                drag
                {
                    type        steadyDrag;
                    tolerance   1e-3;   // relative, in (0, 1)
                    window      5;      // convective times d/Uref
                }
            }
        }
    }
    \endverbatim

SourceFiles
    steadyDrag.C

\*---------------------------------------------------------------------------*/

#ifndef steadyDrag_H
#define steadyDrag_H

#include "runTimeCondition.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBoundary;

namespace functionObjects
{
namespace runTimeControls
{

/*---------------------------------------------------------------------------*\
                         Class steadyDrag Declaration
\*---------------------------------------------------------------------------*/

class steadyDrag
:
    public runTimeCondition
{
public:

    //- Relative range of C_D over the last window and its relative change
    //  still to come
    struct estimate
    {
        scalar range;
        scalar remaining;
    };


private:

    // Private data

        //- The immersed boundary whose particles are judged
        const immersedBoundary& ibm_;

        //- Relative tolerance of the range and of the change to come
        scalar tolerance_;

        //- Window in convective times d/Uref
        scalar window_;

        //- Recent sample times and each particle's C_D at them
        DynamicList<scalar> historyTime_;
        List<DynamicList<scalar>> historyCd_;

        //- immersedBoundary::iterationJumps() at the last sample
        label jumps_;


    // Private Member Functions

        //- Record this step's C_D of every particle (forgetting the samples
        //  before a large jump of the iteration) and keep three windows
        void sample(const scalar window);

        //- Forget the samples before a jump that moved a C_D by more than
        //  half the tolerance
        void forgetBeforeJump(const scalarList& cd);


public:

    //- Runtime type information
    TypeName("steadyDrag");


    // Static Member Functions

        //- Relative range of cd over the last window before t and its
        //  relative change still to come: a geometric series with the ratio
        //  of the last two changes of the window means when they shrink
        //  with one sign, at most ten more like the last, and after a
        //  turning point or an oscillation the larger of the two (GREAT
        //  until three windows hold samples)
        static estimate estimateSteady
        (
            const scalarList& time,
            const scalarList& cd,
            const scalar t,
            const scalar window
        );


    // Constructors

        //- Construct from the condition dictionary
        steadyDrag
        (
            const word& name,
            const objectRegistry& obr,
            const dictionary& dict,
            stateFunctionObject& state
        );


    //- Destructor
    virtual ~steadyDrag() = default;


    // Member Functions

        //- Sample this step; true once every C_D is steady
        virtual bool apply();

        //- Nothing to write
        virtual void write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace runTimeControls
} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
