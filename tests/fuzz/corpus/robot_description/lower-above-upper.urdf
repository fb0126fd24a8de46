<robot name="icub_twin">
<link name="root_link"></link>
<link name="legs"></link>
<link name="stand"></link>
<link name="torso_1"></link>
<link name="torso_2"></link>
<link name="chest"></link>
<link name="neck_1"></link>
<link name="neck_2"></link>
<link name="head"></link>
<link name="eyes_tilt_link"></link>
<link name="r_eye"></link>
<link name="r_eye_camera"></link>
<link name="l_eye"></link>
<link name="l_eye_camera"></link>
<link name="r_shoulder_1"></link>
<link name="r_shoulder_2"></link>
<link name="r_upper_arm"></link>
<link name="r_elbow_1"></link>
<link name="r_forearm"></link>
<link name="r_wrist_1"></link>
<link name="r_hand"></link>
<link name="r_hand_dh_frame"></link>
<link name="r_hand_index_1_link"></link>
<link name="r_hand_index_2_link"></link>
<link name="r_hand_index_tip"></link>
<link name="r_hand_middle_1_link"></link>
<link name="r_hand_middle_2_link"></link>
<link name="r_hand_middle_tip"></link>
<link name="r_hand_ring_1_link"></link>
<link name="r_hand_ring_2_link"></link>
<link name="r_hand_ring_tip"></link>
<link name="r_hand_little_1_link"></link>
<link name="r_hand_little_2_link"></link>
<link name="r_hand_little_tip"></link>
<link name="r_hand_thumb_0_link"></link>
<link name="r_hand_thumb_1_link"></link>
<link name="r_hand_thumb_2_link"></link>
<link name="r_hand_thumb_tip"></link>
<link name="l_shoulder_1"></link>
<link name="l_shoulder_2"></link>
<link name="l_upper_arm"></link>
<link name="l_elbow_1"></link>
<link name="l_forearm"></link>
<link name="l_wrist_1"></link>
<link name="l_hand"></link>
<link name="l_hand_dh_frame"></link>
<link name="l_hand_index_1_link"></link>
<link name="l_hand_index_2_link"></link>
<link name="l_hand_index_tip"></link>
<link name="l_hand_middle_1_link"></link>
<link name="l_hand_middle_2_link"></link>
<link name="l_hand_middle_tip"></link>
<link name="l_hand_ring_1_link"></link>
<link name="l_hand_ring_2_link"></link>
<link name="l_hand_ring_tip"></link>
<link name="l_hand_little_1_link"></link>
<link name="l_hand_little_2_link"></link>
<link name="l_hand_little_tip"></link>
<link name="l_hand_thumb_0_link"></link>
<link name="l_hand_thumb_1_link"></link>
<link name="l_hand_thumb_2_link"></link>
<link name="l_hand_thumb_tip"></link>
<joint name="legs_fixed" type="fixed"><parent link="root_link" /><child link="legs" /></joint>
<joint name="stand_fixed" type="fixed"><parent link="root_link" /><child link="stand" /></joint>
<joint name="torso_pitch" type="revolute"><parent link="root_link" /><child link="torso_1" /><origin xyz="0 0 0" rpy="0 -1.570 1.570" /><axis xyz="0 0 1" /><limit lower="-0.383" upper="1.466" /></joint>
<joint name="torso_roll" type="revolute"><parent link="torso_1" /><child link="torso_2" /><origin xyz="0.032 0 0" rpy="1.570 0 0" /><axis xyz="0 0 1" /><limit lower="-0.680" upper="0.680" /></joint>
<joint name="torso_yaw" type="revolute"><parent link="torso_2" /><child link="chest" /><origin xyz="0 0 -0.005" rpy="1.570 0 -1.570" /><axis xyz="0 0 1" /><limit lower="-1.029" upper="1.029" /></joint>
<joint name="neck_pitch" type="revolute"><parent link="chest" /><child link="neck_1" /><origin xyz="0 -0.002 -0.193" rpy="-1.570 0 -1.570" /><axis xyz="0 0 1" /><limit lower="-0.523" upper="0.383" /></joint>
<joint name="neck_roll" type="revolute"><parent link="neck_1" /><child link="neck_2" /><origin xyz="0 0.033 0" rpy="1.570 0 1.570" /><axis xyz="0 0 1" /><limit lower="-0.349" upper="0.349" /></joint>
<joint name="neck_yaw" type="revolute"><parent link="neck_2" /><child link="head" /><origin xyz="0 0 0.001" rpy="-1.570 0 -1.570" /><axis xyz="0 0 1" /><limit lower="-0.785" upper="0.785" /></joint>
<joint name="eyes_tilt" type="revolute"><parent link="head" /><child link="eyes_tilt_link" /><origin xyz="0 -0.054 0.082" rpy="-1.570 0 1.570" /><axis xyz="0 0 1" /><limit lower="-0.523" upper="0.523" /></joint>
<joint name="r_eye_pan" type="revolute"><parent link="eyes_tilt_link" /><child link="r_eye" /><origin xyz="0 0 0.034" rpy="-1.570 0 0" /><axis xyz="0 0 1" /><limit lower="-0.959" upper="0.523" /></joint>
<joint name="r_eye_camera_fixed" type="fixed"><parent link="r_eye" /><child link="r_eye_camera" /><origin xyz="0 0 0" rpy="1.570 0 -1.570" /></joint>
<joint name="l_eye_pan" type="revolute"><parent link="eyes_tilt_link" /><child link="l_eye" /><origin xyz="0 0 -0.034" rpy="-1.570 0 0" /><axis xyz="0 0 1" /><limit lower="-0.523" upper="0.959" /></joint>
<joint name="l_eye_camera_fixed" type="fixed"><parent link="l_eye" /><child link="l_eye_camera" /><origin xyz="0 0 0" rpy="1.570 0 -1.570" /></joint>
<joint name="r_shoulder_pitch" type="revolute"><parent link="chest" /><child link="r_shoulder_1" /><origin xyz="0.006 0.022 -0.143" rpy="1.570 0 -1.832" /><axis xyz="0 0 1" /><limit lower="-1.666" upper="0.087" /></joint>
<joint name="r_shoulder_roll" type="revolute"><parent link="r_shoulder_1" /><child link="r_shoulder_2" /><origin xyz="0 0 -0.107" rpy="1.570 0 -1.570" /><axis xyz="0 0 1" /><limit lower="0" upper="2.806" /></joint>
<joint name="r_shoulder_yaw" type="revolute"><parent link="r_shoulder_2" /><child link="r_upper_arm" /><origin xyz="0 0 0" rpy="-1.570 0 -1.570" /><axis xyz="0 0 1" /><limit lower="-0.645" upper="1.745" /></joint>
<joint name="r_elbow" type="revolute"><parent link="r_upper_arm" /><child link="r_elbow_1" /><origin xyz="0.003 0.014 -0.152" rpy="-1.570 0 -1.832" /><axis xyz="0 0 1" /><limit lower="1.850" upper="0.095" /></joint>
<joint name="r_wrist_prosup" type="revolute"><parent link="r_elbow_1" /><child link="r_forearm" /><origin xyz="0.015 0 0" rpy="1.570 0 0" /><axis xyz="0 0 1" /><limit lower="-0.872" upper="0.872" /></joint>
<joint name="r_wrist_pitch" type="revolute"><parent link="r_forearm" /><child link="r_wrist_1" /><origin xyz="0 0 -0.141" rpy="1.570 0 -1.570" /><axis xyz="0 0 1" /><limit lower="-1.134" upper="0.174" /></joint>
<joint name="r_wrist_yaw" type="revolute"><parent link="r_wrist_1" /><child link="r_hand" /><origin xyz="0 0 0" rpy="1.570 0 1.570" /><axis xyz="0 0 1" /><limit lower="-0.436" upper="0.436" /></joint>
<joint name="r_hand_dh_frame_fixed" type="fixed"><parent link="r_hand" /><child link="r_hand_dh_frame" /><origin xyz="-0.062 0 0.025" rpy="0 0 3.141" /></joint>
<joint name="r_hand_index_1" type="revolute"><parent link="r_hand" /><child link="r_hand_index_1_link" /><origin xyz="-0.062 0.021 0.017" rpy="0 0 3.141" /><axis xyz="0 -1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_index_2" type="revolute"><parent link="r_hand_index_1_link" /><child link="r_hand_index_2_link" /><origin xyz="0.025 0 0" rpy="0 0 0" /><axis xyz="0 -1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_index_tip_fixed" type="fixed"><parent link="r_hand_index_2_link" /><child link="r_hand_index_tip" /><origin xyz="0.041 0 0" rpy="0 0 0" /></joint>
<joint name="r_hand_middle_1" type="revolute"><parent link="r_hand" /><child link="r_hand_middle_1_link" /><origin xyz="-0.064 0.007 0.017" rpy="0 0 3.141" /><axis xyz="0 -1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_middle_2" type="revolute"><parent link="r_hand_middle_1_link" /><child link="r_hand_middle_2_link" /><origin xyz="0.028 0 0" rpy="0 0 0" /><axis xyz="0 -1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_middle_tip_fixed" type="fixed"><parent link="r_hand_middle_2_link" /><child link="r_hand_middle_tip" /><origin xyz="0.043 0 0" rpy="0 0 0" /></joint>
<joint name="r_hand_ring_1" type="revolute"><parent link="r_hand" /><child link="r_hand_ring_1_link" /><origin xyz="-0.062 -0.007 0.017" rpy="0 0 3.141" /><axis xyz="0 -1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_ring_2" type="revolute"><parent link="r_hand_ring_1_link" /><child link="r_hand_ring_2_link" /><origin xyz="0.025 0 0" rpy="0 0 0" /><axis xyz="0 -1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_ring_tip_fixed" type="fixed"><parent link="r_hand_ring_2_link" /><child link="r_hand_ring_tip" /><origin xyz="0.041 0 0" rpy="0 0 0" /></joint>
<joint name="r_hand_little_1" type="revolute"><parent link="r_hand" /><child link="r_hand_little_1_link" /><origin xyz="-0.058 -0.021 0.017" rpy="0 0 3.141" /><axis xyz="0 -1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_little_2" type="revolute"><parent link="r_hand_little_1_link" /><child link="r_hand_little_2_link" /><origin xyz="0.021 0 0" rpy="0 0 0" /><axis xyz="0 -1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_little_tip_fixed" type="fixed"><parent link="r_hand_little_2_link" /><child link="r_hand_little_tip" /><origin xyz="0.036 0 0" rpy="0 0 0" /></joint>
<joint name="r_hand_thumb_0" type="revolute"><parent link="r_hand" /><child link="r_hand_thumb_0_link" /><origin xyz="0.005 0.01 0.017" rpy="0 0 3.141" /><axis xyz="-1 0 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_thumb_1" type="revolute"><parent link="r_hand_thumb_0_link" /><child link="r_hand_thumb_1_link" /><origin xyz="0 -0.021 0" rpy="0 0 0" /><axis xyz="0 0 1" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_thumb_2" type="revolute"><parent link="r_hand_thumb_1_link" /><child link="r_hand_thumb_2_link" /><origin xyz="0 -0.026 0" rpy="0 0 0" /><axis xyz="0 0 1" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="r_hand_thumb_tip_fixed" type="fixed"><parent link="r_hand_thumb_2_link" /><child link="r_hand_thumb_tip" /><origin xyz="0 -0.036 0" rpy="0 0 0" /></joint>
<joint name="l_shoulder_pitch" type="revolute"><parent link="chest" /><child link="l_shoulder_1" /><origin xyz="-0.006 0.022 -0.143" rpy="-1.570 0 1.832" /><axis xyz="0 0 1" /><limit lower="-1.666" upper="0.087" /></joint>
<joint name="l_shoulder_roll" type="revolute"><parent link="l_shoulder_1" /><child link="l_shoulder_2" /><origin xyz="0 0 0.107" rpy="-1.570 0 1.570" /><axis xyz="0 0 1" /><limit lower="0" upper="2.806" /></joint>
<joint name="l_shoulder_yaw" type="revolute"><parent link="l_shoulder_2" /><child link="l_upper_arm" /><origin xyz="0 0 0" rpy="1.570 0 -1.570" /><axis xyz="0 0 1" /><limit lower="-0.645" upper="1.745" /></joint>
<joint name="l_elbow" type="revolute"><parent link="l_upper_arm" /><child link="l_elbow_1" /><origin xyz="0.003 0.014 0.152" rpy="-1.570 0 1.308" /><axis xyz="0 0 1" /><limit lower="0.095" upper="1.850" /></joint>
<joint name="l_wrist_prosup" type="revolute"><parent link="l_elbow_1" /><child link="l_forearm" /><origin xyz="-0.015 0 0" rpy="1.570 0 0" /><axis xyz="0 0 1" /><limit lower="-0.872" upper="0.872" /></joint>
<joint name="l_wrist_pitch" type="revolute"><parent link="l_forearm" /><child link="l_wrist_1" /><origin xyz="0 0 0.141" rpy="1.570 0 -1.570" /><axis xyz="0 0 1" /><limit lower="-1.134" upper="0.174" /></joint>
<joint name="l_wrist_yaw" type="revolute"><parent link="l_wrist_1" /><child link="l_hand" /><origin xyz="0 0 0" rpy="1.570 0 1.570" /><axis xyz="0 0 1" /><limit lower="-0.436" upper="0.436" /></joint>
<joint name="l_hand_dh_frame_fixed" type="fixed"><parent link="l_hand" /><child link="l_hand_dh_frame" /><origin xyz="0.062 0 -0.025" rpy="0 0 0" /></joint>
<joint name="l_hand_index_1" type="revolute"><parent link="l_hand" /><child link="l_hand_index_1_link" /><origin xyz="0.062 -0.021 -0.017" rpy="0 0 0" /><axis xyz="0 1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_index_2" type="revolute"><parent link="l_hand_index_1_link" /><child link="l_hand_index_2_link" /><origin xyz="0.025 0 0" rpy="0 0 0" /><axis xyz="0 1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_index_tip_fixed" type="fixed"><parent link="l_hand_index_2_link" /><child link="l_hand_index_tip" /><origin xyz="0.041 0 0" rpy="0 0 0" /></joint>
<joint name="l_hand_middle_1" type="revolute"><parent link="l_hand" /><child link="l_hand_middle_1_link" /><origin xyz="0.064 -0.007 -0.017" rpy="0 0 0" /><axis xyz="0 1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_middle_2" type="revolute"><parent link="l_hand_middle_1_link" /><child link="l_hand_middle_2_link" /><origin xyz="0.028 0 0" rpy="0 0 0" /><axis xyz="0 1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_middle_tip_fixed" type="fixed"><parent link="l_hand_middle_2_link" /><child link="l_hand_middle_tip" /><origin xyz="0.043 0 0" rpy="0 0 0" /></joint>
<joint name="l_hand_ring_1" type="revolute"><parent link="l_hand" /><child link="l_hand_ring_1_link" /><origin xyz="0.062 0.007 -0.017" rpy="0 0 0" /><axis xyz="0 1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_ring_2" type="revolute"><parent link="l_hand_ring_1_link" /><child link="l_hand_ring_2_link" /><origin xyz="0.025 0 0" rpy="0 0 0" /><axis xyz="0 1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_ring_tip_fixed" type="fixed"><parent link="l_hand_ring_2_link" /><child link="l_hand_ring_tip" /><origin xyz="0.041 0 0" rpy="0 0 0" /></joint>
<joint name="l_hand_little_1" type="revolute"><parent link="l_hand" /><child link="l_hand_little_1_link" /><origin xyz="0.058 0.021 -0.017" rpy="0 0 0" /><axis xyz="0 1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_little_2" type="revolute"><parent link="l_hand_little_1_link" /><child link="l_hand_little_2_link" /><origin xyz="0.021 0 0" rpy="0 0 0" /><axis xyz="0 1 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_little_tip_fixed" type="fixed"><parent link="l_hand_little_2_link" /><child link="l_hand_little_tip" /><origin xyz="0.036 0 0" rpy="0 0 0" /></joint>
<joint name="l_hand_thumb_0" type="revolute"><parent link="l_hand" /><child link="l_hand_thumb_0_link" /><origin xyz="-0.005 -0.01 -0.017" rpy="0 0 0" /><axis xyz="1 0 0" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_thumb_1" type="revolute"><parent link="l_hand_thumb_0_link" /><child link="l_hand_thumb_1_link" /><origin xyz="0 -0.021 0" rpy="0 0 0" /><axis xyz="0 0 1" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_thumb_2" type="revolute"><parent link="l_hand_thumb_1_link" /><child link="l_hand_thumb_2_link" /><origin xyz="0 -0.026 0" rpy="0 0 0" /><axis xyz="0 0 1" /><limit lower="-0.087" upper="1.570" /></joint>
<joint name="l_hand_thumb_tip_fixed" type="fixed"><parent link="l_hand_thumb_2_link" /><child link="l_hand_thumb_tip" /><origin xyz="0 -0.036 0" rpy="0 0 0" /></joint></robot>
