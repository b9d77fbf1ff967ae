# eyehand::rig — see README.md
