# Physics validation cases (simulation versus exact theory) are registered here, one readable case file each.
# The DEM engine (issue "DEM engine") brings the first cases; see verify/README.md for the case format.
