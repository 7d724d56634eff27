# Touch sensor readings, one value per named sensor.
std_msgs/Header header
string[] names
float32[] values
# Where each sensor is (its site's centre, in header.frame_id), one per name; may be empty.
# The sim fills it (world frame) so a bag replays the touch markers without the sim's model.
geometry_msgs/Point[] positions
