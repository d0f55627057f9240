%YAML:1.0
# AprilTag detector (vservo detect --marker apriltag [--family F --tag-id N --tag-size M
# --decimation D --threads T] --config FILE). These are the compiled-in defaults
# (src/features/AprilTagParams.h explains each one); a key left out keeps its default.
family: "36h11"
tag_id: 0
# Side of the black square in metres; 0 = no pose.
tag_size: 0.0
decimation: 1.0
threads: 1
