<annotation>
	<filename>crlf.jpg</filename>
	<object>
		<name>box</name>
		<bndbox><xmin>1</xmin><ymin>1</ymin><xmax>2</xmax><ymax>2</ymax></bndbox>
		<index>1</index><father></father><children><num>1</num><num>2</num></children>
	</object>
</annotation>
