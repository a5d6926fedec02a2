<?xml version="1.0" encoding="utf-8"?>
<!-- unknown elements everywhere, attributes, CDATA, entities, decimals, no <depth> -->
<annotation verified="yes">
	<source><database>VMRD</database><annotator id="7">a &amp; b</annotator></source>
	<folder>VMRD</folder>
	<filename>odd.jpg</filename>
	<size><segmented>0</segmented><width>640</width><height>480</height><dpi>72</dpi></size>
	<object>
		<name>  Mobile Phone &lt;&gt; "q" </name>
		<occluded>1</occluded>
		<bndbox><xmin>1.5</xmin><ymin> 2 </ymin><angle>0.25</angle><xmax>+639</xmax><ymax>4.8e2</ymax></bndbox>
		<index>-3</index>
		<difficult>1</difficult>
		<father/>
		<children>
			<num>11</num>
			<num> 0 </num>
		</children>
		<attributes source="relabel &amp; check"><colour><![CDATA[red <dark>]]></colour></attributes>
	</object>
	<note>checked</note>
	<object>
		<name>cup</name><pose>Left</pose><truncated>1</truncated><difficult>0</difficult>
		<bndbox><xmax>20</xmax><ymax>20</ymax><xmin>10</xmin><ymin>10</ymin></bndbox>
		<index>11</index><father><num>-3</num></father><children></children>
	</object>
</annotation>
