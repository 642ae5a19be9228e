# The grading checks (grading/README.md): each exercise's checks and golden, linked with known
# answers — the classic mistakes, and right answers written otherwise than brougham's — must
# fail exactly the checks named here and pass the rest. Label `grading`, built with
# BROUGHAM_EXERCISE_SOLUTIONS only (ctest -L exercise never runs them).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# brougham_grading(<n> <answer> GOLDEN pass|fail [FAILING <check>...])
function(brougham_grading number answer)
  cmake_parse_arguments(arg "" "GOLDEN" "FAILING" ${ARGN})
  set(name grading_${number}_${answer})
  add_library(${name}_answer STATIC ${CMAKE_CURRENT_SOURCE_DIR}/q${number}_${answer}.cpp)
  target_link_libraries(${name}_answer PUBLIC exercise_${number}_interface)
  target_include_directories(${name}_answer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_executable(${name}_checks $<TARGET_OBJECTS:exercise_${number}_checks_objects>)
  target_link_libraries(${name}_checks PRIVATE ${name}_answer GTest::gtest_main)
  add_executable(${name}_render $<TARGET_OBJECTS:exercise_${number}_render_objects>)
  target_link_libraries(${name}_render PRIVATE ${name}_answer)
  string(REPLACE ";" "," failing "${arg_FAILING}")
  add_test(NAME grading.${number}.${answer}.checks
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/expect.py checks
                   $<TARGET_FILE:${name}_checks> "${failing}")
  add_test(NAME grading.${number}.${answer}.golden
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/expect.py golden ${arg_GOLDEN}
                   $<TARGET_FILE:${name}_render> ${exercise_brougham}
                   ${exercise_${number}_dir}/scene.toml ${exercise_${number}_dir}/golden.png
                   ${CMAKE_CURRENT_BINARY_DIR}/${name}.png ${exercise_${number}_compare})
  set_tests_properties(grading.${number}.${answer}.checks grading.${number}.${answer}.golden
                       PROPERTIES LABELS grading TIMEOUT 120)
endfunction()

brougham_grading(1 tutorial_matrix GOLDEN fail FAILING
                 AQuarterTurnAboutPlusXSendsYToPlusZ EveryMatrixIsARotation
                 MatchesBroughamOnTenThousandRandomRotations RotatesVectorsAsTheQuaternionDoes
                 TheMatrixOfAProductIsTheProductOfTheMatrices
                 TutorialErratumRow2Column3Is2yzMinus2wx TutorialErratumRow3Column2Is2yzPlus2wx)
# The transpose is a rotation too (the inverse one): only the checks that look at which
# rotation, and at the storage order, fail.
brougham_grading(1 row_major GOLDEN fail FAILING
                 AQuarterTurnAboutPlusXSendsYToPlusZ MatchesBroughamOnTenThousandRandomRotations
                 RotatesVectorsAsTheQuaternionDoes StoredColumnMajorAsGlmReadsIt
                 TheMatrixOfAProductIsTheProductOfTheMatrices
                 TutorialErratumRow2Column3Is2yzMinus2wx TutorialErratumRow3Column2Is2yzPlus2wx)
brougham_grading(1 homogeneous GOLDEN pass)

brougham_grading(2 every_edge_owns GOLDEN fail FAILING
                 AFanCoversEverySampleAroundItsCentreOnce
                 AGridOfSquaresLeavesNoGapAndDrawsNothingTwice
                 AHorizontalEdgeRunningLeftIsABottomEdge ARightEdgeRunsDown
                 ASharedEdgeIsOwnedByExactlyOneTriangle IsTopLeftMatchesBroughamInEveryDirection)
brougham_grading(2 y_up GOLDEN fail FAILING
                 AGridOfSquaresLeavesNoGapAndDrawsNothingTwice
                 AHorizontalEdgeRunningLeftIsABottomEdge ALeftEdgeRunsUp ARightEdgeRunsDown
                 ATopEdgeIsHorizontalAndRunsRight IsTopLeftMatchesBroughamInEveryDirection)
# Exact while the products fit 53 bits, so the scene (a 96-pixel window) cannot tell: only the
# guard band's coordinates catch it.
brougham_grading(2 double GOLDEN pass FAILING EdgeFunctionIsExactAtTheLargestCoordinates)
brougham_grading(2 written_out GOLDEN pass)

brougham_grading(3 screen_space GOLDEN fail FAILING
                 AGrazingFloorIsMostlyNearItsNearVertex HalfwayOnScreenIsNotHalfwayOnTheSurface
                 MatchesBroughamOnRandomTriangles)
brougham_grading(3 times_w GOLDEN fail FAILING
                 AGrazingFloorIsMostlyNearItsNearVertex HalfwayOnScreenIsNotHalfwayOnTheSurface
                 MatchesBroughamOnRandomTriangles)
brougham_grading(3 normalized_weights GOLDEN pass)

brougham_grading(4 phong GOLDEN fail FAILING
                 ABackFaceIsLitFromItsOwnSide
                 DrawsAScenesMaterialThroughTheRegistryAsBroughamsBlinnPhongDoes
                 MatchesBroughamsBlinnPhongOnRandomFragments
                 PointLightsFallOffAsOneOverDistanceSquared
                 TheHighlightUsesTheHalfVectorNotTheReflection
                 TheViewVectorRunsFromTheSurfaceToTheEye)
brougham_grading(4 lambert_only GOLDEN fail FAILING
                 ABackFaceIsLitFromItsOwnSide
                 DrawsAScenesMaterialThroughTheRegistryAsBroughamsBlinnPhongDoes
                 MatchesBroughamsBlinnPhongOnRandomFragments
                 PointLightsFallOffAsOneOverDistanceSquared
                 TheHighlightUsesTheHalfVectorNotTheReflection
                 TheViewVectorRunsFromTheSurfaceToTheEye)
brougham_grading(4 no_nl_guard GOLDEN fail FAILING
                 MatchesBroughamsBlinnPhongOnRandomFragments NoHighlightFromALightBehindTheSurface)
brougham_grading(4 written_out GOLDEN pass)
