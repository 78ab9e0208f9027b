extends: no_such_file.yaml
