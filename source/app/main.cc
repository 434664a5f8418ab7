// The ifem application: `ifem scene.prm`. See ifem::app::run_application().

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <ifem/app/application.h>

#include <exception>
#include <iostream>

int
main(int argc, char **argv)
{
  try
    {
      dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      return ifem::app::run_application(argc, argv);
    }
  catch (const std::exception &e)
    {
      std::cerr << "ifem: internal error: " << e.what() << std::endl;
      return 3;
    }
}
