# eyehand::sim — see README.md
