// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// GoogleTest entry point with deal.II's MPI/thread set-up (deal.II is an MPI build).
#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
