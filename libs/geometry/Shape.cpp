#include "geometry/Shape.hpp"

#include "geometry/Box.hpp"
#include "geometry/Cylinder.hpp"
#include "geometry/PointInput.hpp"
#include "geometry/Polygon.hpp"
#include "geometry/StlSurface.hpp"
#include "geometry/Tank.hpp"

namespace mps::geometry {

const Selector<Shape::Constructor::Function>& Shape::types()
{
    // A new shape type is one line here.
    static const Selector<Constructor::Function> table("shape type", {
        {"box", Constructor::of<Box>},
        {"tank", Constructor::of<Tank>},
        {"polygon", Constructor::of<Polygon>},
        {"cylinder", Constructor::of<Cylinder>},
        {"stl", Constructor::of<StlSurface>},
    });
    return table;
}

const Selector<Shape::Role>& Shape::roles()
{
    static const Selector<Role> table("role", {
        {"fluid", Role::fluid},
        {"wall", Role::wall},
    });
    return table;
}

Shape::Shape(const std::string& name, const Dictionary& dict, int dimension,
             std::initializer_list<std::string_view> ownKeywords)
    : name_(name), where_(dict.where())
{
    std::vector<std::string> valid = {"type", "role", "U"};
    valid.insert(valid.end(), ownKeywords.begin(), ownKeywords.end());
    dict.checkKeywords(valid);
    typeName_ = dict.get<std::string>("type");
    role_ = roles().select(dict, "role");
    U_ = dict.found("U") ? readPoint(dict, "U", dimension) : Vector::Zero();
}

std::unique_ptr<Shape> Shape::New(const std::string& name, const Dictionary& dict, const ShapeContext& context)
{
    return types().select(dict, "type")(name, dict, context);
}

} // namespace mps::geometry
