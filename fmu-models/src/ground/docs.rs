//! documentation/index.html of GroundMotion.

use fmi2_export::ModelInfo;

pub fn index_html(info: &ModelInfo) -> String {
    let intro = r#"
<p><b>GroundMotion</b> is a ground acceleration source as an FMI 2.0 Co-Simulation FMU: one output
<code>ag</code> [m/s2], to connect to the plant's <code>ag</code>. It gives the motions of the
project's master (<code>cosim --motion</code>) with the same samples:</p>
<ul>
<li><code>motion = 0</code> random: band-limited random 0-20 Hz, <code>rms</code>, <code>seed</code>,
<code>duration</code>;</li>
<li><code>motion = 1</code> kanaiTajimi: white noise through the Kanai-Tajimi soil filter
(15.6 rad/s, 0.6) under 2 s envelope ramps;</li>
<li><code>motion = 2</code> record: <code>resources/ground_motion.csv</code> inside this FMU (two
columns, time [s] and ag [m/s2], a uniform step from t = 0; the SSP archive of the project puts the
motion it was written for there, e.g. El Centro).</li>
</ul>
<p>A built-in excitation is generated at <code>sampleStep / timeScale</code> on its own time axis,
then its time axis is multiplied by <code>timeScale</code>; a record's time axis is multiplied by
<code>timeScale</code> and it is interpolated linearly at <code>sampleStep</code>. With
<code>pga</code> &gt; 0 the samples are scaled so that their peak is <code>pga</code>. At a
communication point on the sample grid ag is the sample; between samples, linear interpolation;
after the end, 0. Use the communication step as <code>sampleStep</code>.</p>
<p>An FMU written by <code>cosim ground-motion --motion M</code> carries one motion for a tool
without the project's master: the record (if M is one) in <code>resources/ground_motion.csv</code>
and its parameters' start values in <code>resources/start_values.txt</code>, from which it
describes itself (modelDescription.xml and GUID).</p>
"#;
    fmi2_export::description::documentation_html(info, intro)
}
