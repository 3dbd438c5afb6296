find_package(GTest REQUIRED)
find_package(fcl REQUIRED)

file(GLOB MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp)
add_executable(model_tests ${MODEL_TESTS})
target_link_libraries(model_tests PRIVATE scalempa_models fcl GTest::gtest_main)
# ompl_db_test opens the databases `--ompl-db` writes with SQLite's C library (top/CMakeLists.txt).
target_link_libraries(model_tests PRIVATE PkgConfig::SQLITE3)
target_compile_definitions(model_tests PRIVATE
  SCALEMPA_BINARY="$<TARGET_FILE:scalempa>" SCALEMPA_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(model_tests scalempa)
# Graphviz's dot renders `scalempa netlist --dot` in netlist_cli_test (skipped if not found);
# scripts/check_packages.sh checks that it comes from scripts/packages.txt, as the build's tools.
find_program(DOT_EXECUTABLE dot)
target_compile_definitions(model_tests PRIVATE
  SCALEMPA_DOT="$<$<BOOL:${DOT_EXECUTABLE}>:${DOT_EXECUTABLE}>")

include(GoogleTest)

# ctest label `sanitize`: the fast part of the suite that .ci/run runs under AddressSanitizer and
# UBSan (scripts/setup.sh test --sanitize -L sanitize): 520 of the 631 tests in December 2026. Each
# binary is discovered twice, with a GoogleTest filter and with its complement, so every test is
# discovered exactly once and a new or renamed test lands in the unlabelled part. Left out: the
# arm (viperx300, rozum, baxter) grid-planner path tests, OMPL's refined drone run, the 1,002-point
# and the GNU parallel cluster sweeps, the hostile-command fuzz cases (each may run for its whole
# 30 s limit, which a sanitized build can pass), the full-disk runs whose outputs fail after the
# simulation (an exception thrown after SystemC has switched stacks: Debian's SystemC has no
# AddressSanitizer fiber annotations, so ASan warns "ignoring requested __asan_handle_no_return"
# and reports false stack errors, google/sanitizers#189), the trace window found empty only after
# the simulation (its error is thrown there too: the same false report, then a stall to its
# limit), the slow SystemC timing studies, the latency-critical rule's bench-resources runs (some
# hundred simulations) and the arm equivalence tests except rozum_default.
# TEST_FILTER needs CMake 3.22 (Debian 12 has 3.25); with an older CMake nothing is labelled.
set(SANITIZE_MODEL_EXCLUDED
  "Robots/GridPlannerPaths.*/viperx300:Robots/GridPlannerPaths.*/rozum:Robots/GridPlannerPaths.*/baxter:Refine/DronePlanningRuns.*/1:SweepCluster.SlurmArraysAreSplitAtMaxArraySize:SweepCluster.GnuParallelRunsTheJobListToTheLocalSweepsResults:Fuzz.HostileCommands:FullDisk.AVcdCutShortIsAnError:FullDisk.EveryOtherOutputFailsProperly:MistakeMessages.TraceWindowPastTheLastBatchWritesNothing:LatencyCriticalRule.*")
set(SANITIZE_SIM_TESTS
  SimTest.LoopOfDepthOneFifosDeadlocksAndIsReported
  SimTest.SameLoopWithDepthTwoFinishes
  SimTest.RealDesignFinishesWithoutDeadlock
  SimTest.BruteNeighborSearchDoesNotUseTheNodeGridMemory
  SimTest.SameConfigAndSeedGiveIdenticalRunReports
  SimTest.VcdHoldsTheTracedSignals
  SimTest.TraceHoldsEveryModuleAndAWindowKeepsOnlyItsBatches
  SimTest.HalvingSatResourcesFillsTheCheckPointQueueWhenSatBound
  SimTest.SmallerNodeGridMemoryRaisesProbeDepthAndCycles
  SimTest.BackpressureChangesCyclesNotThePlan
  AllRobots/EquivalenceTest.*/drone_*
  AllRobots/EquivalenceTest.*/drone80_*
  AllRobots/EquivalenceTest.*/rozum_default
  Depths/SpeculativeEquivalenceTest.*/drone_*
  SimTest.TreeCapacityEndsTheTaskMemoryFullInModelAndPlanner
  MemoryPortsTest.EachMemoryTakesItsPortsAndLatencyFromItsSection
  MemoryPortsTest.ReadsAndWritesAreCountedPerBank
  MemoryPortsTest.OutOfRangeBankOrNegativeCountIsAnAddressError
  MemoryPortsTest.TransactionWithoutExtensionIsOneAccessToBankZero
  Ports/BurstTest.BurstTakesEveryFreePortOfACycle/*
  MemoryPortsTest.DependentChainIssuesEachAccessWhenThePreviousReturns
  MemoryPortsTest.ShortAccessDuringALongChainUsesTheFreePort
  MemoryPortsTest.ShortAccessFillsTheIdleCyclesOfAChainOnOnePort
  MemoryPortsTest.TwoSimultaneousBurstsShareThePorts
  MemoryPortsTest.BurstBehindAChainTakesTheCyclesTheChainLeavesIdle
  MemoryPortsTest.GridAndLinkedMemoryArePortGroupsOfTheirOwn
  MemoryPortsTest.RequestAfterThePortsFreeUpDoesNotWait
  MemoryPortsTest.IndependentChainsPipelineOnOnePort
  MemoryPortsTest.IndependentChainsUseEveryPort
  MemoryPortsTest.ChainsWaitForTheirAddresses
  MemoryPortsTest.AccessesToTheSameBankConflict
  MemoryPortsTest.ReserveBooksWithoutWaiting
  SlotCalendar.GrowsToTheFurthestBookingAndForgetsThePast
  MemoryContentsTest.ExplorationTreeMemoryHoldsTheKernelsTree
  MemoryContentsTest.ObstacleObbMemoryHoldsTheTasksObstacles
  MemoryContentsTest.ObstacleHashGridMemoryHoldsTheGridOfTheTasksObstacles
  MemoryContentsTest.ObstacleHashGridMemoryTooSmallEndsTheTaskMemoryFull
  MemoryContentsTest.MultiresHashGridMemoryIsAGridIndexOverTheKernelsTree
  MemoryInventoryTest.BanksAreSizedByTheirConfigSectionAndMaxDof
  MemoryInventoryTest.OnlyTheDofWideWordsGrowWithMaxDof
  MemoryInventoryTest.EachMemoryIsReportedUnderItsDocumentedModule
  PowerDesign.AreaGrowsWithLanesUnitsAndMemorySizes
  PowerDesign.TheDefaultDesignCountsItsResources
  PowerDesign.ThePaperSizedDesignLandsOnThePaper
  PowerDesign.PartsAddUpToTheTotals
  PowerDesign.NoActivityLeavesOnlyLeakageAndTheClock
  PowerDesign.TheSameCountsGiveTheSameEnergy
  PowerDesign.ASatTestCostsItsMultipliesAdditionsAndComparisons
  PowerDesign.ActivityOutsideTheDesignIsAnError
  PowerDesign.AMemoryOutsideTheTableNamesItselfAndItsKey
  PowerDesign.BruteCollisionCheckBuildsNoObstacleGridMemory
  PowerDesign.BruteNeighborSearchBuildsNoNodeGridMemory
  SimTest.SamplingModuleDrawsTheKernelsBatchInTheDocumentedTime
  SimTest.SamplingModuleHeaderCountsAcceptedAndDrawnSamples
  SimTest.SamplingModuleLfsrLanesChangeOnlyTheCycles
  SimTest.SamplingDefaultsToLfsrLanesInTheModuleAndThePlanner
  SimTest.SamplerAndSamplingVariantFollowEachOther
  SimTest.SamplerContradictingTheSamplingVariantIsAnErrorNamingBoth
  SimTest.SamplingModuleRngVariantDrawsTheRngStreamInTheSameTime
  SimTest.SamplingModuleRefusesAPlannerDrawingTheOtherStream
  SimTest.NeighborSearchModuleBruteSteersAndDeduplicatesAsTheKernel
  SimTest.NeighborSearchModuleBruteTakesTheDocumentedTimePerJob
  SimTest.NeighborSearchModuleGridUsesTheEnginesAnswersAndCandidateCounts
  SimTest.NeighborSearchModuleBigJobFinishesFasterWithMoreDistanceUnits
  SimTest.NeighborSearchModuleLanesShareTheDistanceUnits
  SimTest.CollisionCheckModuleRoutesExtensionsAndAnswersRequestsAsMotionFree
  SimTest.CollisionCheckModuleDoesTheSoftwareCheckersSatWorkOnAFreeMotion
  SimTest.CollisionCheckModuleBruteLinksNoObstacleGridMemory
  SimTest.CollisionCheckModuleBruteTakesTheDocumentedTimeOnOneUnit
  SimTest.GridEngineAnswersAsGridIndexInTheDocumentedTime
  SimTest.GridEngineLookupTimeScalesWithMemoryLatency
  SimTest.GridEngineRefusesInsertsWhenTheMemoryIsFull
  SimTest.NoGridEngineAcceptsInsertsAndRefusesLookups
  SimTest.TreeRefinementModuleSpeculativeCommitsTheSoftwarePlannersTree
  SimTest.TreeRefinementModuleSerialCommitsTheSoftwarePlannersTree
  SimTest.TreeRefinementModuleSerialKeepsOneCheckInFlightAndTakesLonger
  SimTest.VariantDefinedInATestPlansLikeTheSoftwareAndCostsItsOwnTime
  SimTest.VariantDefinedInATestIsUnknownToTheBuiltinRegistry
  Robots/MbrTreeEquivalenceTest.*/drone_*
  SimTest.MbrTreeNeighborSearchReadsRecordsAsDependentChains
  Designs/PriorDesignTest.*/drone_*
  SimTest.MbrTreeCollisionCheckTimeFollowsItsMemoryAndTesters
  Widths/FixedDatapathTest.*/drone_*
  SimTest.OnlyAFixedDatapathTakesAnotherWidth
)
list(JOIN SANITIZE_SIM_TESTS ":" SANITIZE_SIM)
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.22)
  gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*-${SANITIZE_MODEL_EXCLUDED}"
    PROPERTIES LABELS sanitize)
  gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${SANITIZE_MODEL_EXCLUDED}")
else()
  gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)
endif()

# The SystemC model's tests: a second binary, since SystemC's own main() calls sc_main (defined
# in sim/sim_main.cpp, which runs the GoogleTest suite) and each test elaborates its own design
# in a fresh simulation context (sim/sim_fixture.h).
file(GLOB SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_executable(sim_tests ${SIM_TESTS})
target_link_libraries(sim_tests PRIVATE scalempa_cli scalempa_sim fcl GTest::gtest)
target_compile_definitions(sim_tests PRIVATE SCALEMPA_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.22)
  gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${SANITIZE_SIM}"
    PROPERTIES TIMEOUT 300 LABELS sanitize)
  gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*-${SANITIZE_SIM}"
    PROPERTIES TIMEOUT 300)
else()
  gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
