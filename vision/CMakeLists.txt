# eyehand::vision — see README.md
