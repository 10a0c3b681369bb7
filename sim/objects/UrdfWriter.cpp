#include "sim/objects/UrdfWriter.h"

#include <QXmlStreamWriter>

#include <sstream>

namespace adarpg::sim {
namespace {

/// Numbers as the object files' URDF has always had them: 9 significant digits.
QString number(double x) {
  std::ostringstream s;
  s.precision(9);
  s << x;
  return QString::fromStdString(s.str());
}

QString triple(const Eigen::Vector3d& v) { return number(v.x()) + ' ' + number(v.y()) + ' ' + number(v.z()); }

QString text(const std::string& s) { return QString::fromStdString(s); }

void writeOrigin(QXmlStreamWriter& x, const UrdfOrigin& o) {
  x.writeEmptyElement("origin");
  x.writeAttribute("xyz", triple(o.xyz));
  x.writeAttribute("rpy", triple(o.rpy));
}

void writeGeometry(QXmlStreamWriter& x, const UrdfGeometry& g) {
  x.writeStartElement("geometry");
  switch (g.kind) {
  case UrdfGeometry::Kind::Box:
    x.writeEmptyElement("box");
    x.writeAttribute("size", triple(g.size));
    break;
  case UrdfGeometry::Kind::Cylinder:
    x.writeEmptyElement("cylinder");
    x.writeAttribute("radius", number(g.size.x()));
    x.writeAttribute("length", number(g.size.y()));
    break;
  case UrdfGeometry::Kind::Sphere:
    x.writeEmptyElement("sphere");
    x.writeAttribute("radius", number(g.size.x()));
    break;
  case UrdfGeometry::Kind::Mesh:
    x.writeEmptyElement("mesh");
    x.writeAttribute("filename", text(g.mesh));
    break;
  }
  x.writeEndElement();
}

void writeLink(QXmlStreamWriter& x, const UrdfLink& l) {
  x.writeStartElement("link");
  x.writeAttribute("name", text(l.name));
  if (const auto& in = l.inertial) {
    x.writeStartElement("inertial");
    writeOrigin(x, in->origin);
    x.writeEmptyElement("mass");
    x.writeAttribute("value", number(in->mass));
    x.writeEmptyElement("inertia");
    x.writeAttribute("ixx", number(in->ixx));
    x.writeAttribute("ixy", number(in->ixy));
    x.writeAttribute("ixz", number(in->ixz));
    x.writeAttribute("iyy", number(in->iyy));
    x.writeAttribute("iyz", number(in->iyz));
    x.writeAttribute("izz", number(in->izz));
    x.writeEndElement();
  }
  for (const auto& v : l.visuals) {
    x.writeStartElement("visual");
    writeOrigin(x, v.origin);
    writeGeometry(x, v.geometry);
    if (!v.material.empty()) {
      x.writeStartElement("material");
      x.writeAttribute("name", text(v.material));
      x.writeEmptyElement("color");
      x.writeAttribute("rgba", triple(v.rgb) + " 1");
      x.writeEndElement();
    }
    x.writeEndElement();
  }
  for (const auto& c : l.collisions) {
    x.writeStartElement("collision");
    writeOrigin(x, c.origin);
    writeGeometry(x, c.geometry);
    x.writeEndElement();
  }
  x.writeEndElement();
}

void writeJoint(QXmlStreamWriter& x, const UrdfJoint& j) {
  x.writeStartElement("joint");
  x.writeAttribute("name", text(j.name));
  x.writeAttribute("type", text(j.type));
  writeOrigin(x, j.origin);
  x.writeEmptyElement("parent");
  x.writeAttribute("link", text(j.parent));
  x.writeEmptyElement("child");
  x.writeAttribute("link", text(j.child));
  x.writeEmptyElement("axis");
  x.writeAttribute("xyz", triple(j.axis));
  if (j.limit) {
    x.writeEmptyElement("limit");
    x.writeAttribute("lower", number((*j.limit)[0]));
    x.writeAttribute("upper", number((*j.limit)[1]));
    x.writeAttribute("effort", number((*j.limit)[2]));
    x.writeAttribute("velocity", number((*j.limit)[3]));
    // Said outright: a model without <dynamics> gets a loader's default friction and damping,
    // while this joint's resistance is all in the mechanism's rules.
    x.writeEmptyElement("dynamics");
    x.writeAttribute("damping", "0");
    x.writeAttribute("friction", "0");
  }
  x.writeEndElement();
}

} // namespace

std::string writeUrdf(const UrdfDocument& doc) {
  QByteArray bytes;
  QXmlStreamWriter x(&bytes);
  x.setAutoFormatting(true);
  x.setAutoFormattingIndent(1);
  x.writeStartDocument();
  x.writeStartElement("robot");
  x.writeAttribute("name", text(doc.name));
  for (const auto& l : doc.links) writeLink(x, l);
  for (const auto& j : doc.joints) writeJoint(x, j);
  x.writeEndElement();
  x.writeEndDocument();
  return bytes.toStdString();
}

} // namespace adarpg::sim
