<component name="ObjSequence" family="io">
  <doc>Writes the map's faces as one Wavefront OBJ per frame, OUT/PREFIX_FRAME.obj, one vertex per vertex cell (the lips of a tear are separate vertices). Each file is written under a temporary name and renamed, so a file that exists is whole.</doc>
  <param name="prefix" type="string" default="frame" doc="file name prefix"/>
  <state reads="gmap frame geometry"/>
</component>
