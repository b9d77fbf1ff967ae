# eyehand::protocols
