# One layer of derive's library at a time, below the command line (unit/<layer>/).
derive_add_test(unit/base/test_output_files)
derive_add_test(unit/symbolic/test_expression_parser)
derive_add_test(unit/model/test_units)
derive_add_test(unit/io/test_model_file)
derive_add_test(unit/io/test_urdf_import)
derive_add_test(unit/mechanics/test_mechanics)
derive_add_test(unit/checks/test_paper_check)
derive_add_test(unit/checks/test_singularities)
