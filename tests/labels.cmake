# CTest labels of the discovered certimesh-tests, by test name ("Suite.Test", with the
# instantiation prefix of parameterized suites). CTest reads this file after the discovered
# tests (tests/CMakeLists.txt appends it to TEST_INCLUDE_FILES), so certimesh_tests lists them.
#   fast   everything not slow: `ctest -L fast` is the edit-test loop (under a minute, 2 cores)
#   slow   whole-table proofs (every row of Table 3.2, uniform and graded; the mutations), the
#          mesher matrices and refinement property runs, real models, Theorem 14, the CLI end to
#          end, the large random property tests
#   proof  the proofs and what they stand on: enumeration, branch and bound, intervals, ch. 4
#   cli    runs the certimesh binary
# `ctest` without -L runs everything.
set(certimesh_slow_tests
  "^AllRows/"                      # Table32Row, GradedRow (every row), StuffingMatrix
  "^Rows/GradedMatrix\\."
  "^Table32Mutations\\."
  "^SurfaceGradedUncut\\."       # two rows of the red-green local-size uncut scheme
  "^SurfaceGradedCut\\."         # row 9 of the full surface-graded scheme (stuffed and cut parts)
  "^SurfaceGradedGrid\\.PointGradingCascadesWithoutGreenTwoClasses$"
  "^SurfaceGradedStuffer\\."     # the surface-graded mesher on spheres and bunny00 (the grid over-refines)
  "^SurfaceGradedPinchSlow\\."   # a thin torus through the pinch repair (three grids of 0.5M background tetrahedra)
  "^SurfaceGradedKuhn\\."        # the Kuhn-grid mesher at the best safe Kuhn alpha: the proof and two meshes
  "^SurfaceGradedReplay\\."      # red-green-local-size-cut.json's row 9 and the Kuhn scheme's (surface-graded.json, 0.33 / 0.41) proofs, their witnesses replayed through the mesher
  "^AngleBnb\\."
  "^CaseEnumerator\\.NoCutBesideWarpedIsImpliedByTheLabelsAndBindsWithoutThem$"  # row 13 without signed-vertices-fixed, twice
  "^AlphaColumnProver\\."
  "^AlphaSearch\\.(ACertificate|TheSafeSearchScreens|WideBoxesAreSplit)"  # searches: a model, screens (tens of s of CPU)
  "^AlphaParetoSlow\\."
  "^AlphaWitness\\.(RangeOverABox|BoxesTouchingAlphaZero)"   # screens at poor α and thousands of MPFR angles
  "^IntervalEnclosure\\.MillionBoxesTetMeasures$"
  "^IntervalAtan2\\.CornersMatchDenseSampling$"
  "^GradedCases\\.MesherWarpsStayInsideTheCaseModel$"
  "^GradedCases\\.DoubleSidedMeshesStayInsideTheCaseModel$"
  "^GradedStuffer\\.DoubleSidedSphereInABox$"
  "^GradedStuffer\\.GradingRateTradesCountMonotonicallyAndKeepsTheBounds$"
  "^Shapes/GradedReference\\."
  "^CliGradedInputs\\."
  "^SchemeCases\\.InteriorGradedEnumerationIsTheGradedOne$"
  "^GradedStuffer\\.ElementCountRatioGrowsWithResolution$"
  "^(Inputs|Shapes)/RefineAlgorithm[0-9]\\."
  "^RefineAlgorithm1\\.GradedUsesFewerVerticesThanUniform$"
  "^LatticeTheorem14\\."
  "^LatticeReports\\.Theorem14MatchesCommitted$"
  "^CliRealModels\\."
  "^CliProve\\."
  "^CliSearchAlpha\\.APoint"
  "^CliSearchAlpha\\.GradedPoints"
  "^CliSearchAlpha\\.ParetoFront"
  "^CliProveScheme\\.UniformRow"
  "^RefineCli\\."
  "^CliStuff\\.CheckBoundsPassesForEveryRowOnATorus$"
  "^GradedStuffer\\.Cli"
  "^PublicApi\\.ProveRowTwo$"
  "^CertificateCheck\\.Accepts" "^CertificateCheckSlow\\."  # certimesh-check on real certificates
  "^Row13/CertificateMutation\\."
  "^ImproveImprover\\.MonotoneOnAPerturbedLatticeMesh$")
set(certimesh_proof_tests
  "^AllRows/(Table32Row|GradedRow|SchemeRow)\\." "^Scheme" "^Table32Mutations\\." "^AngleBnb\\." "^Alpha(Box|ColumnProver|Search|Setting|UnsafeBox|Witness)\\."
  "^CaseEnumerator\\." "^GradedCases\\." "^GradedTable\\." "^Lattice" "^Interval" "^CliProve\\."
  "^CertificateCheck" "^Row13/CertificateMutation\\.")
set(certimesh_cli_tests "^Cli" "^RefineCli\\." "\\.Cli")

foreach(test IN LISTS certimesh_tests)
  set(labels fast)
  foreach(pattern IN LISTS certimesh_slow_tests)
    if(test MATCHES "${pattern}")
      set(labels slow)
      break()
    endif()
  endforeach()
  foreach(kind proof cli)
    foreach(pattern IN LISTS certimesh_${kind}_tests)
      if(test MATCHES "${pattern}")
        list(APPEND labels ${kind})
        break()
      endif()
    endforeach()
  endforeach()
  # COST: `ctest -j` starts the slow tests first when it has no timings yet (a fresh clone,
  # CI), so that no long test starts last and runs alone on one core.
  if(labels MATCHES "^slow")
    set_tests_properties("${test}" PROPERTIES LABELS "${labels}" COST 100)
  else()
    set_tests_properties("${test}" PROPERTIES LABELS "${labels}")
  endif()
endforeach()
