foreach(t gaussian_policy baseline policy_export transfer)
  lwrl_test(test_${t} SOURCES test_${t}.cpp LIBS lwrl_policies)
  lwrl_use_torch(test_${t})
endforeach()

# The export test writes policy.pt and its expected actions for the Python check (a fixture).
set(export_dir ${CMAKE_CURRENT_BINARY_DIR}/export_fixture)
set_tests_properties(test_policy_export PROPERTIES
  ENVIRONMENT "LWRL_SOURCE_DIR=${PROJECT_SOURCE_DIR};LWRL_EXPORT_DIR=${export_dir}"
  FIXTURES_SETUP policy_export)
add_test(NAME test_policy_export_python
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_exported_policy.py ${export_dir})
set_tests_properties(test_policy_export_python PROPERTIES
  FIXTURES_REQUIRED policy_export SKIP_RETURN_CODE 77)
