# eyehand::contract — the checks a rig backend must pass (contract.h), run by
# `eyehand contract` and installed for a vendor's own tests.
add_library(eyehand_contract contract.cc)
add_library(eyehand::contract ALIAS eyehand_contract)
target_include_directories(eyehand_contract PUBLIC ${EYEHAND_SOURCE_DIR})
target_link_libraries(eyehand_contract PUBLIC eyehand_rig PRIVATE opencv_core eyehand::warnings)
