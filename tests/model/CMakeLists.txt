# Tests of eyehand::model: URDF loading and checks, meshes, kinematics (no physics).
eyehand_add_folder_tests(PREFIX model LIBS eyehand::model eyehand::image_files opencv_imgcodecs LABELS model)
