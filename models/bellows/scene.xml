<mujoco model="bellows scene">
  <include file="robot.xml"/>
  <statistic center="0 0 0.1503" extent="0.3608"/>
  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <global azimuth="120" elevation="-20" offwidth="1280" offheight="960"/>
  </visual>
  <asset>
    <texture type="2d" name="grid" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>
  <worldbody>
    <light pos="0 0 0.9019" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0.601 0.601 0.05" pos="0 0 -0.0090"
          material="grid" contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
