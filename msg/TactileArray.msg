# Touch sensor readings, one value per named sensor.
std_msgs/Header header
string[] names
float32[] values
