#pragma once

#include <Eigen/Core>
#include <vector>

#include "workcell/hpa/grid.h"

namespace workcell::hpa {

/// The outer cells of one grid row (Eq. 11-12): the first and last coloured columns of row j.
struct RowExtent {
  int row = 0;
  int first = 0;  ///< i_{j,F}
  int last = 0;   ///< i_{j,L}
};

/// First sweep (Eq. 11-12): the outer cells of every row that has a coloured cell, bottom to
/// top. Rows without coloured cells are abandoned, as the paper says.
std::vector<RowExtent> SweepRows(const Occupancy& occupancy);

/// Splits swept rows into runs of consecutive rows. Where rows without cells separate parts of
/// the region, each run becomes a loop of its own.
std::vector<std::vector<RowExtent>> SplitIntoRuns(const std::vector<RowExtent>& rows);

/// Second sweep (Eq. 13-14) over one run: an outer index that is a strict local extreme with
/// respect to both neighbouring rows is replaced by the nearer of their indices (min for a
/// hollow-side spike, max for the other). Neighbours are read from the unmodified first sweep,
/// so the result does not depend on sweep direction. The paper exempts rows with j < 2 or
/// j > N_z - 2; here the exempt rows are the first and last of each run, the only ones without
/// two neighbours.
void CorrectNeighbours(std::vector<RowExtent>* run);

/// The boundary point array (Section 2.4) of one run: centres of the first cells bottom to top,
/// then of the last cells top to bottom, one closed loop in (r, z), last point not repeated.
/// Consecutive duplicates (a row whose first and last cell coincide) appear once.
std::vector<Eigen::Vector2d> BoundaryPointArray(const std::vector<RowExtent>& run,
                                                const Occupancy& occupancy);

}  // namespace workcell::hpa
