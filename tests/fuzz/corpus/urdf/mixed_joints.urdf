<robot name="m"><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
<joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint>
<joint name="j2" type="prismatic"><parent link="b"/><child link="c"/><origin xyz="0.1 0 0" rpy="0 0.3 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
<joint name="j3" type="fixed"><parent link="c"/><child link="d"/></joint>
</robot>
