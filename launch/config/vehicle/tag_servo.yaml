# The vehicle's overrides of src/tag_servo/config/tag_servo.yaml (documented there).
# The printed landing tag: family, id and black-square edge in metres. For a board of
# several tags set board_file to a file like src/tag_servo/config/landing_board.yaml.
tag_family: tag36h11
tag_id: 0
tag_size: 0.38
threads: 2
