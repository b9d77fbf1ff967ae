# eyehand::learner — see README.md
